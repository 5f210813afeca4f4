// sphere_sweep: the union of the spheres S(u) (centre c(u), radius r(u), u in [0, 1]) of each
// segment (docs/shapes.md, "sphere_sweep").
//
// Along a line o + t d, a point is on the sweep's surface only where it lies on an end sphere of
// a segment (u = 0 or 1) or on the envelope: F(t, u) = |o + t d - c(u)|^2 - r(u)^2 = 0 with
// dF/du = 0 (the sphere touching the surface there is a local extreme in u). F is
// A t^2 + B(u) t + C(u) with A = d.d, B = 2 d.(o - c), C = |o - c|^2 - r^2, and dF/du =
// B' t + C'; eliminating t gives the envelope polynomial P(u) = A C'^2 - B B' C' + C B'^2
// (degree 2 for a linear segment, 10 for a cubic one). At each of its roots in [0, 1] both
// crossings of the line with S(u) are candidates (the envelope point is one of them, and
// where B' = 0 it cannot be told from the t of dF/du = 0). Between consecutive candidates
// the inside state is constant, so it is tested once in each gap: the spans are exact
// whatever the candidates include.
#include <algorithm>
#include <cmath>
#include <vector>

#include "tracer/geometry/polynomial.hpp"
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

namespace {

// out = a * b (degrees na, nb).
void poly_mul(const double* a, int na, const double* b, int nb, double* out) {
    for (int i = 0; i <= na + nb; ++i) out[i] = 0.0;
    for (int i = 0; i <= na; ++i)
        for (int j = 0; j <= nb; ++j) out[i + j] += a[i] * b[j];
}

// out = derivative of a (degree n), degree n - 1 (a constant for n = 0).
void poly_deriv(const double* a, int n, double* out) {
    if (n == 0) {
        out[0] = 0.0;
        return;
    }
    for (int i = 1; i <= n; ++i) out[i - 1] = a[i] * double(i);
}

// G(u) = |p - c(u)|^2 - r(u)^2 as coefficients (degree 2 * seg.degree).
int distance_poly(const SweepSegment& s, const Vec3& p, double* g) {
    const int n = s.degree, m = 2 * n;
    for (int i = 0; i <= m; ++i) g[i] = 0.0;
    double w[4], sq[7];
    for (int k = 0; k < 3; ++k) {
        w[0] = p[k] - s.C[0][k];
        for (int i = 1; i <= n; ++i) w[i] = -s.C[i][k];
        poly_mul(w, n, w, n, sq);
        for (int i = 0; i <= m; ++i) g[i] += sq[i];
    }
    poly_mul(s.R, n, s.R, n, sq);
    for (int i = 0; i <= m; ++i) g[i] -= sq[i];
    return m;
}

// The range of a polynomial of degree <= 3 on [0, 1].
void cubic_range(const double* c, int n, double& lo, double& hi) {
    lo = std::min(c[0], poly_eval(c, n, 1.0));
    hi = std::max(c[0], poly_eval(c, n, 1.0));
    if (n < 2) return;
    double dc[3], r[3];
    poly_deriv(c, n, dc);
    const int nr = polynomial_roots(dc, n - 1, 0.0, 1.0, r);
    for (int i = 0; i < nr; ++i) {
        const double v = poly_eval(c, n, r[i]);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
}

// Whether the whole line o + t d meets the box.
bool line_meets_box(const AABB& b, const Vec3& o, const Vec3& d) {
    double tn = -kInf, tf = kInf;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0.0) {
            if (o[i] < b.lo[i] || o[i] > b.hi[i]) return false;
            continue;
        }
        double t1 = (b.lo[i] - o[i]) / d[i], t2 = (b.hi[i] - o[i]) / d[i];
        if (t1 > t2) std::swap(t1, t2);
        tn = std::max(tn, t1);
        tf = std::min(tf, t2);
    }
    return tn <= tf;
}

bool in_box(const AABB& b, const Vec3& p) {
    return p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y && p.z >= b.lo.z && p.z <= b.hi.z;
}

struct SweepCandidate {
    double t;
    int seg;
};

// Both crossings of the line with the sphere (c, r), as candidates.
void sphere_candidates(const Vec3& c, double r, int seg, const Vec3& o, const Vec3& d, std::vector<SweepCandidate>& out) {
    if (!(r != 0.0)) return;
    double t0, t1;
    if (sphere_roots(SphereShape{c, std::abs(r)}, o, d, t0, t1)) {
        out.push_back({t0, seg});
        out.push_back({t1, seg});
    }
}

}  // namespace

double SweepSegment::least(const Vec3& p, double& u_at) const {
    double g[7], dg[6], roots[6];
    const int m = distance_poly(*this, p, g);
    double best = g[0];
    u_at = 0.0;
    const double g1 = poly_eval(g, m, 1.0);
    if (g1 < best) {
        best = g1;
        u_at = 1.0;
    }
    poly_deriv(g, m, dg);
    const int nr = polynomial_roots(dg, m - 1, 0.0, 1.0, roots);
    for (int i = 0; i < nr; ++i) {
        const double v = poly_eval(g, m, roots[i]);
        if (v < best) {
            best = v;
            u_at = roots[i];
        }
    }
    return best;
}

SphereSweepShape make_sphere_sweep(int kind, const std::vector<Vec3>& P, const std::vector<double>& r) {
    auto segs = std::make_shared<std::vector<SweepSegment>>();
    const std::size_t n = std::min(P.size(), r.size());
    if (kind == 0) {
        for (std::size_t i = 0; i + 1 < n; ++i) {
            SweepSegment s;
            s.degree = 1;
            s.C[0] = P[i];
            s.C[1] = P[i + 1] - P[i];
            s.R[0] = r[i];
            s.R[1] = r[i + 1] - r[i];
            segs->push_back(s);
        }
    } else {
        // the power-basis rows of the uniform cubic B-spline (1/6) and of the Catmull-Rom
        // spline (1/2) through the middle two of four points
        static const double kB[4][4] = {{1.0 / 6, 4.0 / 6, 1.0 / 6, 0.0},
                                        {-3.0 / 6, 0.0, 3.0 / 6, 0.0},
                                        {3.0 / 6, -6.0 / 6, 3.0 / 6, 0.0},
                                        {-1.0 / 6, 3.0 / 6, -3.0 / 6, 1.0 / 6}};
        static const double kCR[4][4] = {{0.0, 1.0, 0.0, 0.0},
                                         {-0.5, 0.0, 0.5, 0.0},
                                         {1.0, -2.5, 2.0, -0.5},
                                         {-0.5, 1.5, -1.5, 0.5}};
        const auto& M = kind == 1 ? kB : kCR;
        for (std::size_t i = 0; i + 3 < n; ++i) {
            SweepSegment s;
            s.degree = 3;
            for (int k = 0; k < 4; ++k) {
                s.C[k] = Vec3(0.0);
                s.R[k] = 0.0;
                for (int j = 0; j < 4; ++j) {
                    s.C[k] += M[k][j] * P[i + std::size_t(j)];
                    s.R[k] += M[k][j] * r[i + std::size_t(j)];
                }
            }
            segs->push_back(s);
        }
    }
    SphereSweepShape out;
    for (SweepSegment& s : *segs) {
        // every sphere of the segment lies within the range of c(u) widened by max |r(u)|
        double rlo, rhi;
        cubic_range(s.R, s.degree, rlo, rhi);
        const double rmax = std::max(std::abs(rlo), std::abs(rhi));
        for (int k = 0; k < 3; ++k) {
            const double c[4] = {s.C[0][k], s.C[1][k], s.C[2][k], s.C[3][k]};
            double lo, hi;
            cubic_range(c, s.degree, lo, hi);
            s.box.lo[k] = lo - rmax;
            s.box.hi[k] = hi + rmax;
        }
        s.box = padded(s.box);
        out.box.extend(s.box);
    }
    out.segs = segs;
    return out;
}

bool SphereSweepShape::inside(const Vec3& p) const {
    double u;
    for (const SweepSegment& s : *segs)
        if (in_box(s.box, p) && s.least(p, u) < 0.0) return true;
    return false;
}

void SphereSweepShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double, double, Hits& out) const {
    const double A = glm::dot(d, d);
    if (!(A > 0.0) || segs->empty() || !line_meets_box(box, o, d)) return;
    // re-centred on the line's closest approach to the middle of the sweep, so the
    // coefficients stay of the sweep's size however far the ray starts
    const double tc = glm::dot(box.center() - o, d) / A;
    const Vec3 oc = o + tc * d;
    thread_local std::vector<SweepCandidate> cand;
    cand.clear();
    for (std::size_t si = 0; si < segs->size(); ++si) {
        const SweepSegment& s = (*segs)[si];
        if (!line_meets_box(s.box, oc, d)) continue;
        const int seg = int(si);
        sphere_candidates(s.center(0.0), s.R[0], seg, oc, d, cand);
        sphere_candidates(s.center(1.0), s.radius(1.0), seg, oc, d, cand);
        // B(u) = 2 d.(oc - c(u)), C(u) = |oc - c(u)|^2 - r(u)^2
        const int n = s.degree;
        double B[4], C[7], dB[3], dC[6];
        B[0] = 2.0 * glm::dot(d, oc - s.C[0]);
        for (int i = 1; i <= n; ++i) B[i] = -2.0 * glm::dot(d, s.C[i]);
        const int m = distance_poly(s, oc, C);
        poly_deriv(B, n, dB);
        poly_deriv(C, m, dC);
        // P = A C'^2 - B B' C' + C B'^2
        const int nb1 = std::max(n - 1, 0), nc1 = m - 1;
        double t1[11], t2[11], t3[11], bb[7], b2[5];
        poly_mul(dC, nc1, dC, nc1, t1);            // degree 2 m - 2
        poly_mul(B, n, dB, nb1, bb);               // degree n + nb1
        poly_mul(bb, n + nb1, dC, nc1, t2);        // degree n + nb1 + nc1
        poly_mul(dB, nb1, dB, nb1, b2);            // degree 2 nb1
        poly_mul(C, m, b2, 2 * nb1, t3);           // degree m + 2 nb1
        const int deg = std::max({2 * nc1, n + nb1 + nc1, m + 2 * nb1});
        double Pc[11];
        for (int i = 0; i <= deg; ++i) {
            double v = 0.0;
            if (i <= 2 * nc1) v += A * t1[i];
            if (i <= n + nb1 + nc1) v -= t2[i];
            if (i <= m + 2 * nb1) v += t3[i];
            Pc[i] = v;
        }
        double roots[10];
        const int nr = polynomial_roots(Pc, deg, 0.0, 1.0, roots);
        for (int k = 0; k < nr; ++k) sphere_candidates(s.center(roots[k]), s.radius(roots[k]), seg, oc, d, cand);
    }
    if (cand.empty()) return;
    std::sort(cand.begin(), cand.end(), [](const SweepCandidate& a, const SweepCandidate& b) { return a.t < b.t; });
    // one crossing per position: candidates within the coincidence tolerance are one
    std::size_t w = 0;
    for (std::size_t i = 0; i < cand.size(); ++i) {
        if (w > 0 && cand[i].t - cand[w - 1].t <= coincidence_tolerance(tc + cand[i].t)) continue;
        cand[w++] = cand[i];
    }
    cand.resize(w);
    bool in = false;  // before the first candidate the line is outside (the sweep is bounded)
    Boundary start{};
    double t_start = 0.0;
    for (std::size_t i = 0; i < cand.size(); ++i) {
        const Boundary b{leaf, cand[i].seg, false};
        const bool next_in = i + 1 < cand.size() && inside(oc + (0.5 * (cand[i].t + cand[i + 1].t)) * d);
        if (next_in == in) continue;
        if (next_in) {
            start = b;
            t_start = cand[i].t;
        } else {
            out.spans.push_back(Span{tc + t_start, tc + cand[i].t, start, b});
        }
        in = next_in;
    }
}

Vec3 SphereSweepShape::normal(const Vec3& p, int part, Vec2&) const {
    // the sphere of the segment that p lies on: the least |p - c(u)|^2 - r(u)^2
    double u = 0.0;
    int seg = part;
    if (seg < 0 || seg >= int(segs->size())) {
        double best = kInf;
        for (int i = 0; i < int(segs->size()); ++i) {
            double ui;
            const double v = (*segs)[std::size_t(i)].least(p, ui);
            if (v < best) {
                best = v;
                seg = i;
                u = ui;
            }
        }
    } else {
        (*segs)[std::size_t(seg)].least(p, u);
    }
    return p - (*segs)[std::size_t(seg)].center(u);
}

AABB SphereSweepShape::bounds() const { return box; }
bool SphereSweepShape::solid() const { return true; }

}  // namespace pov::trace
