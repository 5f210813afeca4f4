// Parsers of the primitive shapes (see shapes.hpp).
#include "parser/shapes.hpp"
#include "parser/text.hpp"

namespace pov::parse {

namespace {

Geometry parse_sphere(Parser& p, const Token&) {
    Sphere s;
    s.center = p.parse_vector3();
    p.optional_comma();
    s.radius = p.parse_float();
    return s;
}

Geometry parse_box(Parser& p, const Token&) {
    Box b;
    b.corner1 = p.parse_vector3();
    p.optional_comma();
    b.corner2 = p.parse_vector3();
    return b;
}

Geometry parse_cylinder(Parser& p, const Token& kw) {
    Cylinder c;
    c.base = p.parse_vector3();
    p.optional_comma();
    c.cap = p.parse_vector3();
    p.optional_comma();
    c.radius = p.parse_float();
    if (c.base == c.cap) p.error(kw, "cylinder with equal base and cap points");
    return c;
}

Geometry parse_cone(Parser& p, const Token& kw) {
    Cone c;
    c.base = p.parse_vector3();
    p.optional_comma();
    c.base_radius = p.parse_float();
    p.optional_comma();
    c.cap = p.parse_vector3();
    p.optional_comma();
    c.cap_radius = p.parse_float();
    if (c.base == c.cap) p.error(kw, "cone with equal base and cap points");
    return c;
}

Geometry parse_plane(Parser& p, const Token& kw) {
    Plane pl;
    pl.normal = p.parse_vector3();
    p.optional_comma();
    pl.distance = p.parse_float();
    if (pl.normal == Vec3(0.0)) p.error(kw, "plane with a zero normal");
    return pl;
}

// quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }
Geometry parse_quadric(Parser& p, const Token&) {
    Quadric q;
    q.squares = p.parse_vector3();
    p.optional_comma();
    q.mixed = p.parse_vector3();
    p.optional_comma();
    q.linear = p.parse_vector3();
    p.optional_comma();
    q.constant = p.parse_float();
    return q;
}

Geometry parse_torus(Parser& p, const Token&) {
    Torus t;
    t.major = p.parse_float();
    p.optional_comma();
    t.minor = p.parse_float();
    return t;
}

Geometry parse_disc(Parser& p, const Token&) {
    Disc d;
    d.center = p.parse_vector3();
    p.optional_comma();
    d.normal = p.parse_vector3();
    p.optional_comma();
    d.radius = p.parse_float();
    if (p.accept(',')) d.hole_radius = p.parse_float();
    else if (p.starts_expression(p.peek())) d.hole_radius = p.parse_float();
    return d;
}

Geometry parse_triangle(Parser& p, const Token&) {
    Triangle t;
    for (int i = 0; i < 3; ++i) {
        if (i) p.optional_comma();
        t.p[i] = p.parse_vector3();
    }
    return t;
}

Geometry parse_smooth_triangle(Parser& p, const Token&) {
    SmoothTriangle t;
    for (int i = 0; i < 3; ++i) {
        if (i) p.optional_comma();
        t.p[i] = p.parse_vector3();
        p.optional_comma();
        t.n[i] = p.parse_vector3();
    }
    return t;
}

Geometry parse_polygon(Parser& p, const Token& kw) {
    Polygon poly;
    const int n = p.parse_int("the number of polygon points", 0, 100000000);
    if (n < 3) p.error(kw, "a polygon needs at least 3 points");
    for (int i = 0; i < n; ++i) {
        p.optional_comma();
        const VecVal v = p.parse_vector_val();
        poly.points.emplace_back(v.c[0], v.c[1], v.n == 2 ? 0.0 : v.c[2]);
    }
    return poly;
}

}  // namespace

ShapeParser shape_parser(Kw k) {
    switch (k) {
        case Kw::k_sphere: return parse_sphere;
        case Kw::k_box: return parse_box;
        case Kw::k_cylinder: return parse_cylinder;
        case Kw::k_cone: return parse_cone;
        case Kw::k_plane: return parse_plane;
        case Kw::k_quadric: return parse_quadric;
        case Kw::k_text: return parse_text;
        case Kw::k_torus: return parse_torus;
        case Kw::k_disc: return parse_disc;
        case Kw::k_triangle: return parse_triangle;
        case Kw::k_smooth_triangle: return parse_smooth_triangle;
        case Kw::k_polygon: return parse_polygon;
        default: return nullptr;
    }
}

bool unsupported_shape_keyword(Kw k) {
    switch (k) {
        case Kw::k_blob: case Kw::k_lathe: case Kw::k_sor: case Kw::k_prism:
        case Kw::k_height_field: case Kw::k_superellipsoid: case Kw::k_julia_fractal: case Kw::k_isosurface:
        case Kw::k_parametric: case Kw::k_bicubic_patch: case Kw::k_sphere_sweep: case Kw::k_cubic:
        case Kw::k_quartic: case Kw::k_poly: case Kw::k_polynomial: case Kw::k_light_group:
            return true;
        default: return false;
    }
}

}  // namespace pov::parse
