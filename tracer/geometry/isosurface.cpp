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

// POV-Ray's own query for an isosurface alone (not in CSG): from the ray's origin, the first
// max_trace roots of g = sign * (f - threshold), each the far end of the first interval
// shorter than the accuracy whose far end is below 0, searched left first by halving while
// g(ta) + g(tb) < max_gradient * |d| * (tb - ta) (POV-Ray 3.7 IsoSurface::All_Intersections,
// Function_Find_Root; docs/functions.md). Same subdivision points, so the same roots, hence
// the same trace() results.
struct FirstRoots {
    const IsosurfaceShape& s;
    Vec3 o, d;
    double L;
    double seen = 0.0;  // the largest slope met
    double sign = 1.0;  // POV-Ray's Inv3
    double root = 0.0;

    double g(double t) const { return sign * s.value(o + t * d); }

    // One Function_Find_Root over [t1, t2].
    bool search(double t1, double t2) {
        double g1 = g(t1);
        if (s.open && g1 < 0.0) {
            sign = -sign;
            g1 = -g1;
        }
        const double g2 = g(t2);
        const double t21 = t2 - t1;
        return find_r(t1, g1, t2, g2, s.max_gradient * L * t21, t21, 1.0 / (L * t21), 0);
    }

    // Function_Find_Root_R: t21 is the interval's length, dt the bound over it.
    bool find_r(double ta, double ga, double tb, double gb, double dt, double t21, double len, int depth) {
        const double slope = std::abs((gb - ga) * len);
        if (slope > seen && std::isfinite(slope)) seen = slope;
        if (t21 < s.accuracy || depth > 60) {
            if (gb < 0.0) {
                root = tb;
                return true;
            }
            return false;
        }
        if (!(ga + gb - dt < 0.0)) return false;
        t21 *= 0.5;
        dt *= 0.5;
        const double tm = ta + t21;
        const double gm = g(tm);
        return find_r(ta, ga, tm, gm, dt, t21, 2.0 * len, depth + 1) || find_r(tm, gm, tb, gb, dt, t21, 2.0 * len, depth + 1);
    }
};
}  // namespace

double IsosurfaceShape::value(const Vec3& p) const {
    const double v = (*f)(p.x, p.y, p.z) - threshold;
    return std::isnan(v) ? 1.0 : v;  // a domain error is outside, never a NaN in the image
}

void IsosurfaceShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double, double, Hits& out) const {
    double t1, t2;
    if (!container_chord(*this, o, d, t1, t2)) return;
    if (lone) {
        first_hits(leaf, o, d, t1, t2, out);
        return;
    }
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

// The lone query (FirstRoots): the crossings POV-Ray reports, in increasing t, made into
// spans (a crossing's side follows the search's sign; an end with no crossing has no surface).
void IsosurfaceShape::first_hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double t1, double t2, Hits& out) const {
    if (!(t2 > 0.0)) return;
    FirstRoots q{*this, o, d, glm::length(d)};
    if (!(q.L > 0.0)) return;
    if (t1 < 0.0) t1 = 0.0;
    struct X {
        double t;
        bool enter;
        int part;
    };
    SmallVec<X, 4> xs;
    const double acc = accuracy, near = max_gradient * accuracy * 4.0;
    int found = 0;
    bool far_wall = false;
    if (!open) {
        const double f1 = value(o + t1 * d);
        if (t1 > acc) {
            if (f1 < 0.0) {  // the ray meets the container where the function is inside
                xs.push_back({t1, true, 1});
                ++found;
                q.sign = -1.0;
            }
        } else {
            if (f1 < near) {
                t1 = acc * 5.0;
                if (value(o + t1 * d) < 0.0) q.sign = -1.0;
            }
            far_wall = value(o + t2 * d) < 0.0;
        }
    }
    double tmin = std::min(t1, t2), tmax = t2;
    if (tmax - tmin < acc) return;
    if (tmin < acc && q.sign == 1.0) {
        // the origin on the surface: step in
        if (std::abs(value(o + tmin * d)) < near) {
            tmin = acc * 5.0;
            if (value(o + tmin * d) < 0.0) q.sign = -1.0;
        }
    }
    const int traces = all_intersections ? 10 : max_trace;
    for (; found < traces; ++found) {
        if (!q.search(tmin, tmax)) break;
        xs.push_back({q.root, q.sign > 0.0, 0});
        tmin = q.root + acc * 5.0;
        if (tmax - tmin < acc) break;
        q.sign = -q.sign;
    }
    if (stats && q.seen > 0.0) stats->saw(q.seen);
    if (far_wall && (xs.empty() || xs.back().t < t2)) xs.push_back({t2, false, 1});
    if (xs.empty()) return;
    bool inside = !xs[0].enter;
    double start = -1.0;
    Boundary b0{};
    for (const X& x : xs) {
        if (x.enter) {
            if (inside) continue;
            start = x.t;
            b0 = Boundary{leaf, x.part, false};
            inside = true;
        } else {
            if (!inside || !(x.t > start)) continue;
            out.spans.push_back(Span{start, x.t, b0, Boundary{leaf, x.part, false}});
            inside = false;
        }
    }
    if (inside) out.spans.push_back(Span{start, t2 + 1.0, b0, Boundary{}});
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
