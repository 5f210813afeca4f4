// Parsers of the primitive shapes (see shapes.hpp).
#include "parser/shapes.hpp"
#include "parser/text.hpp"

#include <algorithm>
#include <cmath>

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

// POV-Ray's order of the coefficients of poly, cubic and quartic: the power of x from the
// order down to 0, within it the power of y descending, within that the power of z
// descending (quartic: x^4, x^3 y, x^3 z, x^3, x^2 y^2, ..., z, 1).
// POV-Ray 3.7 source/backend/parser/parse.cpp, Parse_Poly.
Poly standard_poly(Parser& p, const Token& kw, int order) {
    Poly poly;
    poly.order = order;
    p.expect('<', ("before the coefficients of " + kw.text).c_str());
    std::vector<double> c;
    for (;;) {
        c.push_back(p.parse_vector_component());
        if (!p.accept(',')) break;
    }
    p.expect('>', ("after the coefficients of " + kw.text).c_str());
    const std::size_t want = std::size_t(order + 1) * std::size_t(order + 2) * std::size_t(order + 3) / 6;
    if (c.size() != want)
        p.error(kw, kw.text + " of order " + std::to_string(order) + " needs " + std::to_string(want) +
                        " coefficients, not " + std::to_string(c.size()));
    std::size_t n = 0;
    for (int i = order; i >= 0; --i)
        for (int j = order - i; j >= 0; --j)
            for (int k = order - i - j; k >= 0; --k, ++n)
                if (c[n] != 0.0) poly.terms.push_back(PolyTerm{i, j, k, c[n]});
    return poly;
}

// POV-Ray 3.7 accepts orders 2 to 35; povtrace's root solver goes to kMaxPolyOrder.
constexpr int kMaxPolyOrder = 8;

int poly_order(Parser& p, const Token& kw) {
    const Token at = p.peek();
    const int order = p.parse_int("the order of a poly", 2, 35);
    if (order > kMaxPolyOrder)
        p.error(at, kw.text + " of order " + std::to_string(order) + " is not supported (at most " +
                        std::to_string(kMaxPolyOrder) + ")");
    p.optional_comma();
    return order;
}

Geometry parse_poly(Parser& p, const Token& kw) { return standard_poly(p, kw, poly_order(p, kw)); }
Geometry parse_cubic(Parser& p, const Token& kw) { return standard_poly(p, kw, 3); }
Geometry parse_quartic(Parser& p, const Token& kw) { return standard_poly(p, kw, 4); }

// polynomial { N, xyz(i, j, k): c, ... }: the terms by their powers; repeated ones add up.
Geometry parse_polynomial(Parser& p, const Token& kw) {
    Poly poly;
    poly.order = poly_order(p, kw);
    while (p.accept(Kw::k_xyz)) {
        p.expect('(', "after xyz");
        int e[3];
        for (int m = 0; m < 3; ++m) {
            if (m) p.expect(',', "between the powers of xyz()");
            e[m] = p.parse_int("a power in xyz()", 0, 35);
        }
        const Token close = p.expect(')', "after the powers of xyz()");
        if (e[0] + e[1] + e[2] > poly.order)
            p.error(close, "xyz(" + std::to_string(e[0]) + "," + std::to_string(e[1]) + "," + std::to_string(e[2]) +
                               ") is of a higher degree than the polynomial's order " + std::to_string(poly.order));
        p.expect(':', "after xyz()");
        const double c = p.parse_float();
        p.optional_comma();
        auto it = std::find_if(poly.terms.begin(), poly.terms.end(),
                               [&](const PolyTerm& t) { return t.i == e[0] && t.j == e[1] && t.k == e[2]; });
        if (it != poly.terms.end()) it->c += c;
        else poly.terms.push_back(PolyTerm{e[0], e[1], e[2], c});
    }
    return poly;
}

// superellipsoid { <e, n> }: both exponents positive.
Geometry parse_superellipsoid(Parser& p, const Token&) {
    const Token at = p.peek();
    const Vec2 v = p.parse_vector2();
    if (!(v.x > 0.0) || !(v.y > 0.0) || !std::isfinite(v.x) || !std::isfinite(v.y))
        p.error(at, "superellipsoid exponents must be positive");
    return Superellipsoid{v.x, v.y};
}

// sor { n, <r, y>, ... [open] }: POV-Ray's checks (parse.cpp, Parse_Sor; sor.cpp,
// Compute_Sor): at least four points, no negative radius, the heights of the points after
// the second and before the last increasing, and no two points two apart at one height.
Geometry parse_sor(Parser& p, const Token& kw) {
    Sor s;
    const int n = p.parse_int("the number of sor points", 0, 100000000);
    if (n < 4) p.error(kw, "a sor (surface of revolution) needs at least four points");
    for (int i = 0; i < n; ++i) {
        p.optional_comma();
        const Token at = p.peek();
        const Vec2 v = p.parse_vector2();
        if (v.x < 0.0 || (i > 1 && i < n - 1 && v.y <= s.points.back().y))
            p.error(at, "incorrect point in surface of revolution (a negative radius, or a height not above the "
                        "previous point's)");
        if (i >= 2 && std::abs(v.y - s.points[std::size_t(i) - 2].y) < 1e-10)
            p.error(at, "incorrect point in surface of revolution (the same height as the point two before)");
        s.points.push_back(v);
    }
    if (p.accept(Kw::k_open)) s.open = true;
    return s;
}

// isosurface { function { ... } | F  [contained_by { box {a, b} | sphere {c, r} }] [threshold f]
// [accuracy f] [max_gradient f] [evaluate p0, p1, p2] [open] [max_trace n | all_intersections] }
// POV-Ray 3.7 parser/parse.cpp, Parse_Isosurface; the items may come in any order.
Geometry parse_isosurface(Parser& p, const Token& kw) {
    Isosurface iso;
    auto take_function = [&](const std::shared_ptr<const FunctionVal>& f, const Token& at) {
        if (!f->unsupported.empty()) p.unsupported(at, f->unsupported, " (in an isosurface function)");
        if (f->fn->components() != 1 || f->fn->arity() != 3)
            p.error(at, "an isosurface needs a float function of x, y, z (this one takes " +
                            std::to_string(f->fn->arity()) + " parameters)");
        iso.function = f->fn;
    };
    for (;;) {
        const Token t = p.peek();
        if (t.is(Kw::k_function)) {
            p.next();
            take_function(p.parse_function(t), t);
        } else if (t.kind == TokKind::Ident && t.sym && std::holds_alternative<std::shared_ptr<const FunctionVal>>(t.sym->data)) {
            p.next();
            take_function(std::get<std::shared_ptr<const FunctionVal>>(t.sym->data), t);
        } else if (t.is(Kw::k_contained_by)) {
            p.next();
            p.expect('{', "after contained_by");
            const Token s = p.next();
            if (s.is(Kw::k_box)) {
                p.expect('{', "after box");
                const Vec3 a = p.parse_vector3();
                p.optional_comma();
                const Vec3 b = p.parse_vector3();
                p.expect('}', "to close the box");
                iso.sphere_container = false;
                iso.box_lo = glm::min(a, b);
                iso.box_hi = glm::max(a, b);
            } else if (s.is(Kw::k_sphere)) {
                p.expect('{', "after sphere");
                iso.center = p.parse_vector3();
                p.optional_comma();
                iso.radius = std::abs(p.parse_float());
                p.expect('}', "to close the sphere");
                iso.sphere_container = true;
            } else {
                p.error(s, "contained_by takes a box or a sphere");
            }
            p.expect('}', "to close contained_by");
        } else if (t.is(Kw::k_threshold)) {
            p.next();
            iso.threshold = p.parse_float();
        } else if (t.is(Kw::k_accuracy)) {
            p.next();
            iso.accuracy = p.parse_float();
            if (!(iso.accuracy > 0.0)) p.error(t, "isosurface accuracy must be positive");
        } else if (t.is(Kw::k_max_gradient)) {
            p.next();
            iso.max_gradient = p.parse_float();
            if (!(iso.max_gradient > 0.0)) p.error(t, "max_gradient must be positive");
        } else if (t.is(Kw::k_evaluate)) {
            p.next();
            iso.evaluate = true;
            iso.eval.x = p.parse_float();
            p.optional_comma();
            iso.eval.y = p.parse_float();
            p.optional_comma();
            iso.eval.z = p.parse_float();
        } else if (t.is(Kw::k_open)) {
            p.next();
            iso.open = true;
        } else if (t.is(Kw::k_max_trace)) {
            p.next();
            iso.max_trace = p.parse_int("max_trace", 1, 1000000);
        } else if (t.is(Kw::k_all_intersections)) {
            p.next();
            iso.all_intersections = true;
        } else {
            break;
        }
    }
    if (!iso.function) p.error(kw, "an isosurface needs a function");
    return iso;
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
        case Kw::k_poly: return parse_poly;
        case Kw::k_cubic: return parse_cubic;
        case Kw::k_quartic: return parse_quartic;
        case Kw::k_polynomial: return parse_polynomial;
        case Kw::k_superellipsoid: return parse_superellipsoid;
        case Kw::k_sor: return parse_sor;
        case Kw::k_isosurface: return parse_isosurface;
        default: return nullptr;
    }
}

bool unsupported_shape_keyword(Kw k) {
    switch (k) {
        case Kw::k_blob: case Kw::k_lathe: case Kw::k_prism:
        case Kw::k_height_field: case Kw::k_julia_fractal:
        case Kw::k_parametric: case Kw::k_bicubic_patch: case Kw::k_sphere_sweep: case Kw::k_light_group:
            return true;
        default: return false;
    }
}

}  // namespace pov::parse
