#pragma once
// Helpers shared by the shapes whose surface is a set of patches without a closed-form inside
// structure (height_field, blob, prism, lathe): all crossings of a line are collected, sorted,
// and the gaps between them classified by the shape's own inside test, so the spans and the
// inside test agree by construction (docs/shapes.md).
#include <algorithm>
#include <cmath>

#include "tracer/geometry/polynomial.hpp"
#include "tracer/geometry/spans.hpp"

namespace pov::trace {

struct Crossing {
    double t;  // along o + t d (re-centred by the caller if it likes: see `t_offset`)
    int part;
};

// Sorts xs[0..n) and appends to `out` the spans of the gaps whose midpoint is inside, or (not
// solid) the crossings in [wlo, whi] as sheets. `part_for(crossing, entering)` gives the part
// written into each span end (shapes that orient their normal per crossing encode it there);
// a negative part is an invisible end (a span end without a surface, Boundary::leaf null).
// `unbounded`: the line's ends may be inside (classified at points beyond the first and last
// crossings; with no crossing at all, at t = 0). `t_offset` is added to every t written.
template <class Inside, class PartFor>
void spans_from_crossings(Crossing* xs, int n, const Leaf* leaf, const Vec3& o, const Vec3& d, double t_offset,
                          double wlo, double whi, bool solid, bool unbounded, Inside&& inside, PartFor&& part_for,
                          Hits& out) {
    std::sort(xs, xs + n, [](const Crossing& a, const Crossing& b) { return a.t < b.t; });
    auto bnd = [&](const Crossing& x, bool entering) {
        const int p = part_for(x, entering);
        return Boundary{p < 0 ? nullptr : leaf, p, false};
    };
    if (!solid) {
        for (int k = 0; k < n; ++k) {
            const double t = t_offset + xs[k].t;
            if (t >= wlo && t <= whi && xs[k].part >= 0) out.sheets.push_back(Sheet{t, bnd(xs[k], true), false});
        }
        return;
    }
    auto push = [&](double t0, double t1, const Boundary& b0, const Boundary& b1) {
        if (!out.spans.empty() && t0 - out.spans.back().t1 <= coincidence_tolerance(t0)) {
            out.spans.back().t1 = t1;
            out.spans.back().b1 = b1;
        } else if (t1 > t0) {
            out.spans.push_back(Span{t0, t1, b0, b1});
        }
    };
    if (n == 0) {
        if (unbounded && inside(o)) out.spans.push_back(Span{-kInf, kInf, Boundary{}, Boundary{}});
        return;
    }
    if (unbounded) {
        const double s = xs[0].t - (1.0 + std::abs(xs[0].t));
        if (inside(o + s * d)) push(-kInf, t_offset + xs[0].t, Boundary{}, bnd(xs[0], false));
    }
    for (int k = 0; k + 1 < n; ++k) {
        const double s0 = xs[k].t, s1 = xs[k + 1].t;
        if (!(s0 < s1)) continue;
        if (!inside(o + (0.5 * (s0 + s1)) * d)) continue;
        push(t_offset + s0, t_offset + s1, bnd(xs[k], true), bnd(xs[k + 1], false));
    }
    if (unbounded) {
        const double s = xs[n - 1].t + (1.0 + std::abs(xs[n - 1].t));
        if (inside(o + s * d)) push(t_offset + xs[n - 1].t, kInf, bnd(xs[n - 1], true), Boundary{});
    }
}

// The places on [0, 1] where a polynomial g (c[0..deg]) changes sign, with its end values
// given by the caller from the segment's end points exactly (g0 = g(0), g1 = g(1)), so that
// neighbouring segments of a closed curve agree at their shared point and no crossing is lost
// or counted twice there. Values >= 0 count as positive. Calls f(s) for each change.
template <class F>
void sign_changes_01(const double* c, int deg, double g0, double g1, F&& f) {
    double r[kMaxPolyDegree];
    const int m = polynomial_roots(c, deg, 0.0, 1.0, r);
    bool prev = g0 >= 0.0;
    double a = 0.0;
    for (int k = 0; k <= m; ++k) {
        const double b = k < m ? r[k] : 1.0;
        if (!(b > a) && k < m) continue;
        const bool sg = poly_eval(c, deg, 0.5 * (a + b)) >= 0.0;
        if (sg != prev) f(a);
        prev = sg;
        a = b;
    }
    if ((g1 >= 0.0) != prev) f(1.0);
}

// A 2-D cubic curve segment P(s) = ((A s + B) s + C) s + D on s in [0, 1] with its exact end
// points (the control points it interpolates), shared by prism and lathe.
struct CurveSeg {
    Vec2 A{0.0}, B{0.0}, C{0.0}, D{0.0};
    Vec2 p0{0.0}, p1{0.0};  // P(0), P(1) as given by the control points
    int degree = 3;         // 1, 2 or 3
    Vec2 lo{-kInf}, hi{kInf};  // the segment's extent (inside tests skip segments beyond it)
    Vec2 at(double s) const { return ((A * s + B) * s + C) * s + D; }
    // at(s), exact at the two ends
    Vec2 point(double s) const { return s == 0.0 ? p0 : s == 1.0 ? p1 : at(s); }
    Vec2 tangent(double s) const { return (3.0 * A * s + 2.0 * B) * s + C; }
};

// The parameter of the point of `c` nearest to q (sampled, then Newton on the distance).
double nearest_parameter(const CurveSeg& c, const Vec2& q);

}  // namespace pov::trace
