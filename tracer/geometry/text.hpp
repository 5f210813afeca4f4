#pragma once
// One glyph of a `text` object: its outline (lines and quadratic Bezier curves in the xy
// plane, even-odd inside) extruded along z from 0 to depth. Exact: the caps are hit where
// the ray's point lies inside the outline, the walls where the ray's xy line crosses a
// segment (a linear equation for a line, a quadratic in the curve parameter for a curve),
// and the crossings become spans by testing inside between consecutive crossings, so a ray
// through a vertex or along a wall never yields an unbalanced span list.
#include <memory>
#include <vector>

#include "scene/font.hpp"
#include "tracer/geometry/aabb.hpp"
#include "tracer/geometry/spans.hpp"

namespace pov::trace {

struct GlyphGeometry {
    std::shared_ptr<const font::GlyphOutline> outline;
    double depth = 1.0;
    AABB box;  // outline's control-point box x [0, depth] in z
};
GlyphGeometry make_glyph(std::shared_ptr<const font::GlyphOutline> outline, double depth);

// Even-odd point-in-outline test in the glyph plane.
bool glyph_inside_2d(const font::GlyphOutline& g, double x, double y);
// Inside the prism (z in [0, depth], inclusive like POV-Ray's TrueType::Inside).
bool glyph_inside(const GlyphGeometry& g, const Vec3& p);

// One crossing of the line o + t d with the glyph's surface: part 0 front cap (z = 0),
// 1 back cap (z = depth), 2 + k wall of segment k.
struct GlyphCrossing {
    double t;
    int part;
};
// All crossings, sorted by t; and the spans [t0, t1] (as index pairs into the crossings)
// where the line is inside.
struct GlyphSpan {
    GlyphCrossing a, b;
};
void glyph_spans(const GlyphGeometry& g, const Vec3& o, const Vec3& d, std::vector<GlyphSpan>& out);

// The raw normal of `part` at object point p (caps: -z / +z; walls: perpendicular to the
// segment's tangent, oriented outward by the inside test). Not normalised.
Vec3 glyph_normal(const GlyphGeometry& g, const Vec3& p, int part);

// The render shape: members in the uniform shape interface (hits, inside, normal, bounds, solid).
struct GlyphShape {
    GlyphGeometry g;
    void hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const;
    bool inside(const Vec3& p) const { return glyph_inside(g, p); }
    Vec3 normal(const Vec3& p, int part, Vec2& uv) const;
    AABB bounds() const { return g.box; }
    bool solid() const { return true; }
};

}  // namespace pov::trace
