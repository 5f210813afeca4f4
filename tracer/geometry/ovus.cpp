// ovus: two spheres joined by the inner part of a spindle torus (docs/shapes.md, "ovus").
// The solid is POV-Ray's inside test: in the bottom sphere, in the top sphere, or between the
// two junction heights inside the torus's lemon. Its surface along a line can only lie on one
// of the three surfaces, so their crossings (two quadratics and the torus quartic, on the
// whole line) are the candidates, and the inside state is tested between consecutive ones:
// the spans are exact, and the torus's outer ("apple") sheet drops out by itself.
#include <algorithm>
#include <cmath>

#include "tracer/geometry/polynomial.hpp"
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

OvusShape make_ovus(double b, double t) {
    // POV-Ray's Parse_Ovus: the joining circle's radius, centre height and (negative) centre
    // distance from the axis, and the heights where it meets the two spheres
    OvusShape o;
    o.rb = b;
    o.rt = t;
    if (b > t) {
        o.rc = 2.0 * b;
        o.v = 2.0 * t - b - t * t / (2.0 * b);
        o.h = std::sqrt(std::max(0.0, b * b - o.v * o.v));
        o.bottom_y = -o.v;
        o.top_y = (b - o.v) * t / (o.rc - t) + b;
    } else {
        o.rc = 2.0 * t;
        o.v = -2.0 * t + b + 1.5 * t * t / b;
        o.h = std::sqrt(std::max(0.0, t * t - (o.v - b) * (o.v - b)));
        o.top_y = 2.0 * b - o.v;
        o.bottom_y = -o.v * b / (o.rc - b);
    }
    return o;
}

bool OvusShape::inside(const Vec3& p) const {
    if (glm::dot(p, p) < rb * rb) return true;
    const Vec3 q = p - Vec3(0.0, rb, 0.0);
    if (glm::dot(q, q) < rt * rt) return true;
    if (p.y > bottom_y && p.y < top_y) {
        const double rho = std::sqrt(p.x * p.x + p.z * p.z);
        const double e = rho + h, f = p.y - v;
        if (e * e + f * f < rc * rc) return true;
    }
    return false;
}

void OvusShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double, double, Hits& out) const {
    const double A = glm::dot(d, d);
    if (!(A > 0.0)) return;
    // re-centred on the line's closest approach to the middle of the ovus
    const Vec3 mid(0.0, 0.5 * rb, 0.0);
    const double tc = glm::dot(mid - o, d) / A;
    const Vec3 oc = o + tc * d;
    struct Cand {
        double t;
        int part;
    };
    Cand cand[8];
    int n = 0;
    double t0, t1;
    if (sphere_roots(SphereShape{Vec3(0.0), rb}, oc, d, t0, t1)) {
        cand[n++] = {t0, 0};
        cand[n++] = {t1, 0};
    }
    if (sphere_roots(SphereShape{Vec3(0.0, rb, 0.0), rt}, oc, d, t0, t1)) {
        cand[n++] = {t0, 1};
        cand[n++] = {t1, 1};
    }
    // the torus about the y axis through <0, v, 0>: (|q|^2 + h^2 - rc^2)^2 = 4 h^2 (qx^2 + qz^2)
    // with q = oc - <0, v, 0> + s d; its real roots lie within the ovus's box
    const Vec3 q = oc - Vec3(0.0, v, 0.0);
    const double k[3] = {glm::dot(q, q) + h * h - rc * rc, 2.0 * glm::dot(q, d), A};
    const double hz[3] = {q.x * q.x + q.z * q.z, 2.0 * (q.x * d.x + q.z * d.z), d.x * d.x + d.z * d.z};
    double c[5] = {k[0] * k[0], 2.0 * k[0] * k[1], k[1] * k[1] + 2.0 * k[0] * k[2], 2.0 * k[1] * k[2], k[2] * k[2]};
    for (int i = 0; i < 3; ++i) c[i] -= 4.0 * h * h * hz[i];
    // the parameter range of the box |x|, |z| <= rc - h (>= both radii), -rb <= y <= rb + rt
    const double w = std::max({rc - h, rb, rt});
    const Vec3 lo(-w, -rb, -w), hi(w, rb + rt, w);
    double slo = -kInf, shi = kInf;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0.0) {
            if (oc[i] < lo[i] || oc[i] > hi[i]) slo = kInf;
            continue;
        }
        double a = (lo[i] - oc[i]) / d[i], b = (hi[i] - oc[i]) / d[i];
        if (a > b) std::swap(a, b);
        slo = std::max(slo, a);
        shi = std::min(shi, b);
    }
    if (slo <= shi) {
        const double pad = 1e-9 * std::max(1.0, shi - slo);
        double roots[4];
        const int nr = polynomial_roots(c, 4, slo - pad, shi + pad, roots);
        for (int i = 0; i < nr; ++i) cand[n++] = {roots[i], 2};
    }
    if (n == 0) return;
    std::sort(cand, cand + n, [](const Cand& a, const Cand& b) { return a.t < b.t; });
    bool in = false;
    Boundary start{};
    double t_start = 0.0;
    for (int i = 0; i < n; ++i) {
        if (i + 1 < n && cand[i + 1].t - cand[i].t <= coincidence_tolerance(tc + cand[i].t)) continue;
        const bool next_in = i + 1 < n && inside(oc + (0.5 * (cand[i].t + cand[i + 1].t)) * d);
        if (next_in == in) continue;
        const Boundary b{leaf, cand[i].part, false};
        if (next_in) {
            start = b;
            t_start = cand[i].t;
        } else {
            out.spans.push_back(Span{tc + t_start, tc + cand[i].t, start, b});
        }
        in = next_in;
    }
}

Vec2 OvusShape::uv(const Vec3& p) const {
    // POV-Ray's uv (ovus.cpp, CalcUV): as a sphere about <0, rt / 2, 0>
    const Vec3 s(p.x, p.y - 0.5 * rt, p.z);
    const double len = glm::length(s);
    if (!(len > 0.0)) return Vec2(0.0);
    const Vec3 u = s / len;
    const double xz = u.x * u.x + u.z * u.z;
    double theta = 0.0;
    if (xz > 1e-10) {
        theta = std::acos(std::clamp(u.x / std::sqrt(xz), -1.0, 1.0));
        if (u.z < 0.0) theta = 2.0 * M_PI - theta;
        theta /= 2.0 * M_PI;
    }
    return Vec2(theta, 0.5 + std::asin(std::clamp(u.y, -1.0, 1.0)) / M_PI);
}

Vec3 OvusShape::normal(const Vec3& p, int part, Vec2&) const {
    if (part == 0) return p;
    if (part == 1) return p - Vec3(0.0, rb, 0.0);
    const double rho = std::sqrt(p.x * p.x + p.z * p.z);
    if (!(rho > 0.0)) return Vec3(0.0, p.y - v, 0.0);
    return Vec3(p.x * (1.0 + h / rho), p.y - v, p.z * (1.0 + h / rho));
}

AABB OvusShape::bounds() const {
    const double w = std::max({rc - h, rb, rt});
    return padded(AABB{Vec3(-w, -rb, -w), Vec3(w, rb + rt, w)});
}
bool OvusShape::solid() const { return true; }

}  // namespace pov::trace
