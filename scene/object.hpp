#pragma once
// Shapes and CSG as written in the scene: object space geometry, plus the
// modifiers every object can carry. The tracer prepares its own render form.
#include <memory>
#include <variant>
#include <vector>

#include "scene/diagnostic.hpp"
#include "scene/font.hpp"
#include "scene/math.hpp"
#include "scene/photons.hpp"
#include "scene/texture.hpp"

namespace pov {

struct Object;
namespace fn { struct Function; }  // scene/function.hpp

struct Sphere { Vec3 center{0.0}; double radius = 1.0; };
struct Box { Vec3 corner1{-1.0}, corner2{1.0}; };  // corners in any order
struct Cylinder { Vec3 base{0.0}, cap{0.0, 1.0, 0.0}; double radius = 1.0; bool open = false; };
struct Cone {
    Vec3 base{0.0}; double base_radius = 1.0;
    Vec3 cap{0.0, 1.0, 0.0}; double cap_radius = 0.0;
    bool open = false;
};
// Half-space n.p < d is inside; `normal` as written (not necessarily unit).
struct Plane { Vec3 normal{0.0, 1.0, 0.0}; double distance = 0.0; };
// In the xz-plane around the y axis.
struct Torus { double major = 1.0, minor = 0.25; bool sturm = false; };
struct Disc { Vec3 center{0.0}; Vec3 normal{0.0, 1.0, 0.0}; double radius = 1.0, hole_radius = 0.0; };
struct Triangle { Vec3 p[3]; };
struct SmoothTriangle { Vec3 p[3]; Vec3 n[3]; };

// mesh and mesh2 share one representation.
struct MeshData {
    struct Face {
        int v[3] = {0, 0, 0};
        int n[3] = {-1, -1, -1};    // -1: flat (geometric normal)
        int uv[3] = {-1, -1, -1};
        int tex[3] = {-1, -1, -1};  // index into textures; -1: the object's texture
    };
    std::vector<Vec3> vertices;
    std::vector<Vec3> normals;
    std::vector<Vec2> uvs;
    std::vector<Face> faces;
    std::vector<std::shared_ptr<const Texture>> textures;  // texture_list / per-triangle textures
    bool has_inside_vector = false;  // without it a mesh is a surface, never "inside"
    Vec3 inside_vector{0.0, 0.0, 1.0};
};
struct Mesh { std::shared_ptr<const MeshData> data; };

// POV-Ray quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }:
// A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J, negative inside.
struct Quadric { Vec3 squares{1.0, 1.0, 1.0}; Vec3 mixed{0.0}; Vec3 linear{0.0}; double constant = -1.0; };

// poly, cubic, quartic, polynomial: sum of c x^i y^j z^k, negative inside, i + j + k <= order.
struct PolyTerm { int i = 0, j = 0, k = 0; double c = 0.0; };
struct Poly { int order = 2; std::vector<PolyTerm> terms; bool sturm = false; };

// superellipsoid { <e, n> }: (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) < 1.
struct Superellipsoid { double e = 1.0, n = 1.0; };

// sor { n, <radius, height>... }: n >= 4, the inner points' heights increasing.
struct Sor { std::vector<Vec2> points; bool open = false; bool sturm = false; };

// The spline of a prism or lathe outline.
enum class SplineType { Linear, Quadratic, Cubic, Bezier };

// height_field: POV-Ray's heights (0..65535) from the image, top row first, w by h.
struct HeightField {
    int w = 0, h = 0;
    std::shared_ptr<const std::vector<double>> heights;
    double water_level = 0.0;
    bool smooth = false;
};

// blob { threshold t  sphere { c, r, s } cylinder { a, b, r, s } component s, r, c }.
struct BlobComponent {
    bool cylinder = false;
    Vec3 a{0.0}, b{0.0};  // sphere: centre in a
    double radius = 1.0, strength = 1.0;
    Transform transform;  // the component's own transforms (in blob space)
};
struct Blob { std::vector<BlobComponent> components; double threshold = 1.0; bool sturm = false; };

// prism { [spline] [sweep] h1, h2, n, <x, z>... [open] }
struct Prism {
    SplineType spline = SplineType::Linear;
    bool conic = false;
    double h1 = 0.0, h2 = 1.0;
    std::vector<Vec2> points;
    bool open = false, sturm = false;
    bool degenerate = false;  // an unclosed curved outline: POV-Ray ignores the prism
};

// lathe { [spline] n, <r, y>... }
struct Lathe { SplineType spline = SplineType::Linear; std::vector<Vec2> points; bool sturm = false; };

// One or more closed planar outlines (POV-Ray polygon semantics: even-odd over all points).
struct Polygon { std::vector<Vec3> points; };

// One glyph of a `text` object (the parser makes a union of them, as POV-Ray does): the
// outline in the xy plane extruded over z in [0, depth].
struct Glyph { std::shared_ptr<const font::GlyphOutline> outline; double depth = 1.0; };

// isosurface { function {...} contained_by {box|sphere} ... } (POV-Ray 3.7 shape/isosurf.cpp):
// inside where the container holds the point and f(p) - threshold <= 0.
struct Isosurface {
    std::shared_ptr<const fn::Function> function;
    bool sphere_container = false;
    Vec3 box_lo{-1.0}, box_hi{1.0};
    Vec3 center{0.0};
    double radius = 1.0;
    double threshold = 0.0, accuracy = 0.001, max_gradient = 1.1;
    bool evaluate = false;
    Vec3 eval{0.0};  // evaluate P0, P1, P2
    bool open = false;
    int max_trace = 1;
    bool all_intersections = false;
};

// julia_fractal { <c> [quaternion|hypercomplex] [function] max_iteration n precision p
// slice <s>, d } (POV-Ray 3.7 shape/fractal.cpp, math/quatern.cpp, math/hcmplx.cpp;
// docs/shapes.md). The functions in POV-Ray's order; sqr is the default.
enum class JuliaFunc { Exp, Ln, Sin, ASin, Cos, ACos, Tan, ATan, Sinh, ASinh, Cosh, ACosh, Tanh, ATanh, Pwr,
                       Sqr, Cube, Reciprocal };
struct JuliaFractal {
    Vec4 c{1.0, 0.0, 0.0, 0.0};
    bool hypercomplex = false;
    JuliaFunc func = JuliaFunc::Sqr;
    Vec2 exponent{0.0};            // pwr(x, y)
    int max_iteration = 20;
    double step = 1.0 / 20.0;      // 1 / precision
    Vec4 slice{0.0, 0.0, 0.0, 1.0};  // normalised
    double slice_dist = 0.0;
};

// bicubic_patch { type t flatness f u_steps m v_steps n [uv_vectors ...] 16 points }
// (POV-Ray 3.7 shape/bezier.cpp): rendered as POV-Ray renders it, the sub-patches of its
// subdivision as two smooth triangles each (tracer/geometry/bicubic_patch.cpp).
struct BicubicPatch {
    int type = 1;
    double flatness = 0.0;
    int u_steps = 0, v_steps = 0;
    Vec2 st[4] = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};  // uv_vectors
    Vec3 p[4][4];  // p[i][j]: i along u, j along v
};

// parametric { fx, fy, fz  <u1, v1>, <u2, v2>  [contained_by { box | sphere }] [accuracy a]
// [max_gradient g] [precompute depth, x, y, z] } (POV-Ray 3.7 shape/fpmetric.cpp): the surface
// (fx, fy, fz)(u, v) over the uv rectangle, u and v being the functions' x and y. No inside.
struct Parametric {
    std::shared_ptr<const fn::Function> f[3];
    Vec2 uv_lo{0.0}, uv_hi{1.0};
    bool sphere_container = false;
    Vec3 box_lo{-1.0}, box_hi{1.0};
    Vec3 center{0.0};
    double radius = 1.0;
    double accuracy = 0.001, max_gradient = 1.0;
    int precompute_depth = 0;                   // 0: none
    bool precompute[3] = {false, false, false};  // which of x, y, z
};

// sphere_sweep { linear_spline | b_spline | cubic_spline  n, <c>, r, ... [tolerance t] } (POV-Ray
// 3.7 shape/sphsweep.cpp): the union of the spheres whose centre and radius follow the spline.
enum class SweepSpline { Linear, BSpline, CatmullRom };
struct SphereSweep {
    SweepSpline spline = SweepSpline::Linear;
    std::vector<Vec3> centers;
    std::vector<double> radii;
    double tolerance = 1e-6;  // POV-Ray's minimum hit depth; povtrace's crossings are exact
};

// ovus { bottom_radius, top_radius } (POV-Ray 3.7 shape/ovus.cpp): a sphere of the bottom radius
// at the origin and one of the top radius at <0, bottom, 0>, joined by the inner ("lemon") part
// of a spindle torus tangent to both. top >= 2 bottom is a sphere (the parser substitutes it).
struct Ovus { double bottom = 1.0, top = 0.5; };

enum class CsgOp { Union, Merge, Intersection, Difference };
struct Csg {
    CsgOp op = CsgOp::Union;
    std::vector<Object> children;
};

using Geometry = std::variant<Sphere, Box, Cylinder, Cone, Plane, Torus, Disc, Triangle,
                              SmoothTriangle, Mesh, Polygon, Csg, Quadric, Poly,
                              Superellipsoid, Sor, Glyph, Isosurface, HeightField, Blob, Prism, Lathe,
                              JuliaFractal, BicubicPatch, Parametric, SphereSweep, Ovus>;

struct ObjectFlags {
    bool no_shadow = false;
    bool no_image = false;
    bool no_reflection = false;
    bool hollow = false;
    bool double_illuminate = false;
    bool no_radiosity = false;          // invisible to radiosity sample rays
    float radiosity_importance = -1.0f;  // radiosity { importance }; < 0: not given (inherited / default)
    ObjectPhotons photons;  // scene/photons.hpp
    // light_group: the group whose lights light this object (-1: none), and whether the
    // global lights do (-1: not said here; 0 no, 1 yes). Pushed down to the children: the
    // innermost group's lights, the outermost group's global_lights (docs/media.md).
    int light_group = -1;
    signed char global_lights = -1;
    bool lit_by_global() const { return global_lights != 0; }
};

struct Object {
    Geometry geometry;
    Transform transform;  // object space -> world space (children of CSG: relative to parent)
    std::shared_ptr<const Texture> texture;           // null: inherited from the parent / default
    std::shared_ptr<const Texture> interior_texture;  // null: none
    std::shared_ptr<const Interior> interior;         // null: inherited / default
    ObjectFlags flags;
    bool inverse = false;
    std::vector<Object> clipped_by;  // in this object's space (transformed with it)
    std::vector<Object> bounded_by;
    SourceLoc where;  // the shape keyword
};

}  // namespace pov
