// sor { n, <r, y>... [open] }: a surface of revolution about y whose squared radius is, between
// P[i+1] and P[i+2], the cubic r^2(y) = A y^3 + B y^2 + C y + D through r[i+1]^2 and r[i+2]^2
// with the slopes 2 r[i+1] (r[i+2] - r[i]) / (y[i+2] - y[i]) and 2 r[i+2] (r[i+3] - r[i+1]) /
// (y[i+3] - y[i+1]) (POV-Ray 3.7 source/backend/shape/sor.cpp, Compute_Sor); closed by discs
// at the lowest and highest y unless open. Along a ray each segment is a cubic in t (radius^2
// of the ray minus r^2(y(t))), solved on the part of the ray inside the segment's slab; the
// crossings of all segments and the caps are sorted and the gaps between them classified by
// the inside test, so every span is exact (POV-Ray keeps the first roots its solver returns
// within its bounding cylinders, with a 1e-4 depth tolerance).
#include <algorithm>
#include <cmath>

#include "tracer/geometry/polynomial.hpp"
#include "tracer/geometry/bounding_cylinder.hpp"
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

double SorShape::radius2(double y) const {
    if (segs.empty()) return 0.0;
    std::size_t i = std::size_t(std::upper_bound(y0.begin(), y0.end(), y) - y0.begin());
    i = i == 0 ? 0 : std::min(i - 1, segs.size() - 1);
    const Seg& s = segs[i];
    return ((s.A * y + s.B) * y + s.C) * y + s.D;
}

void SorShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    const double a2 = d.x * d.x + d.z * d.z;
    // the bounding cylinder (radius rmax, ymin..ymax) limits every crossing
    double lo, hi;
    if (!upright_cylinder_chord(o, d, ymin, ymax, rmax, lo, hi)) return;
    // re-centred in the middle of that chord, so the cubics are of the shape's size
    const double tc = 0.5 * (lo + hi);
    const Vec3 p = o + tc * d;
    const double L = lo - tc, H = hi - tc;
    const double pb = p.x * d.x + p.z * d.z, pc = p.x * p.x + p.z * p.z;
    Crossing xs[64];
    int nx = 0;
    auto add = [&](double s, int part) {
        if (nx < 64) xs[nx++] = Crossing{s, part};
    };
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const Seg& g = segs[i];
        double sl = L, sh = H;
        if (d.y != 0.0) {
            double s0 = (y0[i] - p.y) / d.y, s1 = (y0[i + 1] - p.y) / d.y;
            if (s0 > s1) std::swap(s0, s1);
            sl = std::max(sl, s0);
            sh = std::min(sh, s1);
        } else if (p.y < y0[i] || p.y > y0[i + 1]) {
            continue;
        }
        if (!(sl <= sh)) continue;
        // y = p.y + s d.y; r^2(y) as a cubic in s
        const double y = p.y, e = d.y;
        double c[4];
        c[3] = -(g.A * e * e * e);
        c[2] = a2 - (3.0 * g.A * y * e * e + g.B * e * e);
        c[1] = 2.0 * pb - (3.0 * g.A * y * y * e + 2.0 * g.B * y * e + g.C * e);
        c[0] = pc - (((g.A * y + g.B) * y + g.C) * y + g.D);
        double r[3];
        const int n = polynomial_roots(c, 3, sl, sh, r);
        for (int k = 0; k < n; ++k) add(r[k], int(i));
    }
    if (!open && d.y != 0.0) {
        const double sb = (ymin - p.y) / d.y, st = (ymax - p.y) / d.y;
        const Vec3 qb = p + sb * d, qt = p + st * d;
        if (qb.x * qb.x + qb.z * qb.z < base_r2) add(sb, int(segs.size()));
        if (qt.x * qt.x + qt.z * qt.z < cap_r2) add(st, int(segs.size()) + 1);
    }
    if (nx == 0) return;
    std::sort(xs, xs + nx, [](const Crossing& u, const Crossing& v) { return u.t < v.t; });
    if (open) {
        for (int k = 0; k < nx; ++k) {
            const double t = tc + xs[k].t;
            if (t >= wlo && t <= whi) out.sheets.push_back(Sheet{t, Boundary{leaf, xs[k].part, false}, false});
        }
        return;
    }
    // classify the gaps: the line starts and ends outside the bounding cylinder
    for (int k = 0; k + 1 < nx; ++k) {
        const double s0 = xs[k].t, s1 = xs[k + 1].t;
        if (!(s0 < s1)) continue;
        if (!inside(p + (0.5 * (s0 + s1)) * d)) continue;
        const double t0 = tc + s0, t1 = tc + s1;
        const Boundary b0{leaf, xs[k].part, false}, b1{leaf, xs[k + 1].part, false};
        if (!out.spans.empty() && out.spans.back().t1 >= t0) {
            out.spans.back().t1 = t1;
            out.spans.back().b1 = b1;
        } else {
            out.spans.push_back(Span{t0, t1, b0, b1});
        }
    }
}

bool SorShape::inside(const Vec3& p) const {
    if (open || p.y < ymin || p.y > ymax) return false;
    return p.x * p.x + p.z * p.z < radius2(p.y);
}

Vec3 SorShape::normal(const Vec3& p, int part, Vec2&) const {
    const int ns = int(segs.size());
    if (part == ns) return Vec3(0.0, -1.0, 0.0);
    if (part == ns + 1) return Vec3(0.0, 1.0, 0.0);
    const Seg& g = segs[std::size_t(std::clamp(part, 0, ns - 1))];
    return Vec3(2.0 * p.x, -((3.0 * g.A * p.y + 2.0 * g.B) * p.y + g.C), 2.0 * p.z);
}

AABB SorShape::bounds() const { return AABB{Vec3(-rmax, ymin, -rmax), Vec3(rmax, ymax, rmax)}; }
bool SorShape::solid() const { return !open; }

SorShape make_sor(const std::vector<Vec2>& P, bool open) {
    SorShape s;
    s.open = open;
    const std::size_t nseg = P.size() - 3;
    s.rmax = 0.0;
    for (std::size_t i = 0; i < nseg; ++i) {
        const double k0 = P[i + 1].x * P[i + 1].x, k1 = P[i + 2].x * P[i + 2].x;
        const double k2 = 2.0 * P[i + 1].x * (P[i + 2].x - P[i].x) / (P[i + 2].y - P[i].y);
        const double k3 = 2.0 * P[i + 2].x * (P[i + 3].x - P[i + 1].x) / (P[i + 3].y - P[i + 1].y);
        const double w1 = P[i + 1].y, w2 = P[i + 2].y;
        // rows: value at w1, value at w2, slope at w1, slope at w2
        glm::dmat4 M;
        const double rows[4][4] = {{w1 * w1 * w1, w1 * w1, w1, 1.0},
                                   {w2 * w2 * w2, w2 * w2, w2, 1.0},
                                   {3.0 * w1 * w1, 2.0 * w1, 1.0, 0.0},
                                   {3.0 * w2 * w2, 2.0 * w2, 1.0, 0.0}};
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) M[c][r] = rows[r][c];
        const glm::dvec4 x = glm::inverse(M) * glm::dvec4(k0, k1, k2, k3);
        SorShape::Seg g{x[0], x[1], x[2], x[3]};
        s.segs.push_back(g);
        // the largest radius on the segment: its ends and the cubic's extrema inside
        double m = std::max(k0, k1);
        const double qa = 3.0 * g.A, qb = 2.0 * g.B, qc = g.C;
        if (qa != 0.0) {
            const double disc = qb * qb - 4.0 * qa * qc;
            if (disc >= 0.0)
                for (double sg : {-1.0, 1.0}) {
                    const double y = (-qb + sg * std::sqrt(disc)) / (2.0 * qa);
                    if (y > w1 && y < w2) m = std::max(m, ((g.A * y + g.B) * y + g.C) * y + g.D);
                }
        } else if (qb != 0.0) {
            const double y = -qc / qb;
            if (y > w1 && y < w2) m = std::max(m, (g.B * y + g.C) * y + g.D);
        }
        s.rmax = std::max(s.rmax, std::sqrt(std::max(0.0, m)));
    }
    for (std::size_t i = 0; i <= nseg; ++i) s.y0.push_back(P[i + 1].y);
    s.ymin = s.y0.front();
    s.ymax = s.y0.back();
    s.base_r2 = std::max(0.0, s.radius2(s.ymin));
    s.cap_r2 = std::max(0.0, s.radius2(s.ymax));
    return s;
}

}  // namespace pov::trace
