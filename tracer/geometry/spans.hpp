#pragma once
// Exact ray-interval lists for CSG (Roth 1982). Along the whole line of a ray, a node's
// volume is a sorted list of disjoint closed spans [t0, t1]; each end remembers the
// surface that bounds it. Infinitely thin surfaces (triangles, discs, open cylinders,
// meshes without inside_vector, polygons) have no volume: they produce "sheets", point
// crossings that CSG keeps or drops with POV-Ray's inside rules.
//
// Coincident surfaces (one deterministic rule): all span ends are swept in order of t; at
// equal t (within the tolerance below), entries are processed before exits (and the left,
// i.e. first-written, operand before the right), so the first-written operand's surface
// bounds the result where two surfaces coincide;
// a result span of zero length is dropped. Consequences:
//   - union/merge of touching solids has no internal surface at the shared face;
//   - intersection of solids that only touch is empty;
//   - A - B where B shares a face with A removes that face (no zero-thickness skin);
//   - A - A is empty and A * A is A.
// "Equal t" means within 1e-9 * max(1, |t|): faces that coincide in the scene but were
// computed through different transforms differ by a few ulps, and must not leave
// rounding-thin skins or cracks (POV-Ray's speckles on flush CSG). So a result span shorter
// than that is dropped, and a result gap shorter than that is closed.
#include "tracer/geometry/aabb.hpp"
#include "tracer/geometry/small_vector.hpp"

namespace pov::trace {

struct Leaf;

struct Boundary {
    const Leaf* leaf = nullptr;  // null: no visible surface (an infinite end or a clipped_by cut)
    int part = 0;                // shape specific: box face, cylinder cap, mesh triangle
    bool flip = false;           // the normal points into the leaf primitive (complemented side)
};

struct Span {
    double t0 = -kInf, t1 = kInf;
    Boundary b0, b1;
};

// A point crossing kept or dropped by the operators' inside rules. Either a thin surface, or
// (inner = true) the boundary of one child of a nested union where it lies inside another
// child: POV-Ray's union keeps every child's crossings, so these surfaces stay visible inside
// the union's volume (b.flip still orients the normal out of that child, so the side the ray
// meets is exact). Inner crossings follow the sheet rules, but strictly (one within the
// coincidence tolerance of another operand's surface is dropped: that surface bounds the
// result there), and a complement drops them (POV-Ray's inverse turns a union into an
// intersection of the inverted children, which keeps no inner surfaces).
struct Sheet {
    double t = 0.0;
    Boundary b;
    bool inner = false;
};

using SpanList = SmallVec<Span, 4>;
using SheetList = SmallVec<Sheet, 4>;

struct Hits {
    SpanList spans;    // sorted, disjoint, t0 < t1, never touching
    SheetList sheets;  // sorted by t
    void clear() {
        spans.clear();
        sheets.clear();
    }
};

// True if t lies in one of the (closed) spans.
bool in_spans(const SpanList& s, double t);

// True if no span and no gap between spans is within the coincidence tolerance: the
// operators' sweep then leaves the list as it is (used to skip an operand that cannot
// touch it).
bool spans_settled(const SpanList& s);

// Span ends closer than kCoincide * max(1, |t|) are one surface position: faces that
// coincide in the scene but went through different transforms differ by a few ulps. The one
// tolerance of every coincidence decision (CSG sweeps, ties between solids, mesh triangles).
inline constexpr double kCoincide = 1e-9;
inline double coincidence_tolerance(double t) { return kCoincide * std::max(1.0, std::abs(t)); }

// Volume complement (ends keep their surfaces with the normal flipped); thin sheets
// unchanged, inner crossings dropped.
void complement(Hits& h);

// a := a op b. Sheets follow POV-Ray's per-operator inside rules:
//   union: all sheets kept; merge: a sheet is kept only outside the other operand's volume;
//   intersection: only inside the other operand's volume.
// union also adds, as inner crossings, the span ends of each operand that lie strictly inside
// the other operand's volume (only those with lo <= t <= hi, the window sheets are wanted in).
void combine_union(Hits& a, const Hits& b, double lo = -kInf, double hi = kInf);
void combine_merge(Hits& a, const Hits& b);
void combine_intersection(Hits& a, const Hits& b);
// a := a - b, i.e. a * complement(b) as complement() and combine_intersection() would
// compute it (bit for bit), without building the complement.
void combine_difference(Hits& a, const Hits& b);
// clipped_by: the volume is cut by the clip volume, but the clip's own surfaces stay
// invisible (the result is open); a's sheets survive only inside the clip volume (inner
// crossings only strictly inside).
void apply_clip(Hits& a, const Hits& clip);

namespace detail {
// The operators' span sweep without its closed forms for one span per operand (tests
// check the closed forms against it). out must not alias a or b.
void sweep_general(const SpanList& a, const SpanList& b, bool intersect, bool hide_b, SpanList& out);
}  // namespace detail

}  // namespace pov::trace
