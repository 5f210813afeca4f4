// isosurface: the surface f(p) = threshold of a compiled user function inside its container
// (POV-Ray 3.7 shape/isosurf.cpp). POV-Ray searches the chord for the first max_trace
// places where f drops below the threshold, bisecting an interval while the function could,
// with slope at most max_gradient, reach zero inside it. povtrace uses the same test but keeps
// every sign change along the chord, so CSG gets the isosurface's exact spans; see
// docs/functions.md.
#include "tracer/geometry/isosurface.hpp"

#include <cmath>
#include <cstdio>

#include "tracer/function/program.hpp"

namespace pov::trace {

namespace {
struct Search {
    const IsosurfaceShape& s;
    Vec3 o, d;
    double L;         // |d|: t is the world ray's parameter
    double bound;     // max_gradient * L
    double seen = 0;  // the largest slope met
    SmallVec<double, 8> roots;

    double at(double t) const { return s.value(o + t * d); }

    void run(double ta, double fa, double tb, double fb, int depth) {
        const double dt = tb - ta;
        if (!(dt > 0.0)) return;
        const double slope = std::abs(fb - fa) / (L * dt);
        if (slope > seen && std::isfinite(slope)) seen = slope;
        const bool ia = fa <= 0.0, ib = fb <= 0.0;
        if (ia != ib) {
            if (dt < s.accuracy || depth > 60) {
                // the crossing between them, by the secant (inside [ta, tb])
                double w = fa / (fa - fb);
                if (!(w >= 0.0 && w <= 1.0)) w = 0.5;
                roots.push_back(ta + w * dt);
                return;
            }
        } else {
            // Lipschitz: no zero inside unless both ends are within reach of it
            if (std::abs(fa) + std::abs(fb) > bound * dt) return;
            if (dt < s.accuracy || depth > 60) return;
        }
        const double tm = 0.5 * (ta + tb);
        const double fm = at(tm);
        run(ta, fa, tm, fm, depth + 1);
        run(tm, fm, tb, fb, depth + 1);
    }
};

bool container_chord(const IsosurfaceShape& s, const Vec3& o, const Vec3& d, double& t1, double& t2) {
    if (s.sphere) return sphere_roots(SphereShape{s.c, s.r}, o, d, t1, t2);
    int f1, f2;
    return box_roots(BoxShape{s.lo, s.hi}, o, d, t1, t2, f1, f2);
}
}  // namespace

double IsosurfaceShape::value(const Vec3& p) const {
    const double v = (*f)(p.x, p.y, p.z) - threshold;
    return std::isnan(v) ? 1.0 : v;  // a domain error is outside, never a NaN in the image
}

void IsosurfaceShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double, double, Hits& out) const {
    double t1, t2;
    if (!container_chord(*this, o, d, t1, t2)) return;
    Search q{*this, o, d, glm::length(d), 0.0};
    if (!(q.L > 0.0)) return;
    q.bound = max_gradient * q.L;
    const double f1 = q.at(t1), f2 = q.at(t2);
    q.run(t1, f1, t2, f2, 0);
    if (stats && q.seen > 0.0) stats->saw(q.seen);
    const Boundary wall = open ? Boundary{} : Boundary{leaf, 1, false};
    const Boundary surface{leaf, 0, false};
    bool inside = f1 <= 0.0;
    double start = t1;
    Boundary b0 = wall;
    for (double r : q.roots) {
        if (inside) {
            if (r > start) out.spans.push_back(Span{start, r, b0, surface});
            inside = false;
        } else {
            start = r;
            b0 = surface;
            inside = true;
        }
    }
    if (inside && t2 > start) out.spans.push_back(Span{start, t2, b0, wall});
}

bool IsosurfaceShape::inside(const Vec3& p) const {
    if (sphere) {
        const Vec3 e = p - c;
        if (glm::dot(e, e) > r * r) return false;
    } else if (p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y || p.z < lo.z || p.z > hi.z) {
        return false;
    }
    return value(p) <= 0.0;
}

Vec3 IsosurfaceShape::normal(const Vec3& p, int part, Vec2&) const {
    if (part == 1) {
        if (sphere) return p - c;
        Vec3 n(0.0);
        const int face = box_face(BoxShape{lo, hi}, p);
        n[face / 2] = (face & 1) ? 1.0 : -1.0;
        return n;
    }
    // POV-Ray's rule: forward differences with the accuracy as step
    const double h = accuracy;
    const double f0 = value(p);
    Vec3 n(value(p + Vec3(h, 0, 0)) - f0, value(p + Vec3(0, h, 0)) - f0, value(p + Vec3(0, 0, h)) - f0);
    if (!(n.x != 0.0 || n.y != 0.0 || n.z != 0.0) || !std::isfinite(n.x + n.y + n.z)) return Vec3(1.0, 0.0, 0.0);
    return n;
}

AABB IsosurfaceShape::bounds() const {
    if (sphere) return AABB{c - Vec3(r), c + Vec3(r)};
    return AABB{lo, hi};
}

bool IsosurfaceShape::solid() const { return true; }

std::string isosurface_gradient_warning(const IsosurfaceStats& s) {
    const double found = s.max_found.load(std::memory_order_relaxed), set = s.max_gradient;
    if (s.evaluate || !(found > 1e-10) || !(set > 1e-10)) return {};
    const double diff = set - found, prop = std::abs(set / found);
    char buf[400];
    if ((prop <= 0.9 && diff <= -0.5) || ((prop <= 0.95 || diff <= -0.1) && set < 10.0)) {
        std::snprintf(buf, sizeof buf,
                      "The maximum gradient found was %0.3f, but max_gradient of the\n"
                      "isosurface was set to %0.3f. The isosurface may contain holes!\n"
                      "Adjust max_gradient to get a proper rendering of the isosurface.",
                      float(found), float(set));
        return buf;
    }
    if (diff >= 10.0 || (prop >= 1.1 && diff >= 0.5)) {
        std::snprintf(buf, sizeof buf,
                      "The maximum gradient found was %0.3f, but max_gradient of\n"
                      "the isosurface was set to %0.3f. Adjust max_gradient to\n"
                      "get a faster rendering of the isosurface.",
                      float(found), float(set));
        return buf;
    }
    return {};
}

}  // namespace pov::trace
