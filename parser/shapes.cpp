// Parsers of the primitive shapes (see shapes.hpp).
#include "parser/shapes.hpp"
#include "parser/text.hpp"

#include <algorithm>
#include <cmath>

namespace pov::parse {

namespace {

// The fixed items of a shape, in order, with optional commas between them: read_items(p, a, b)
// reads a vector or a float (by the variable's type) for each.
void read_item(Parser& p, Vec3& v) { v = p.parse_vector3(); }
void read_item(Parser& p, Vec2& v) { v = p.parse_vector2(); }
void read_item(Parser& p, double& v) { v = p.parse_float(); }
template <class... T>
void read_items(Parser& p, T&... items) {
    bool first = true;
    (((first ? void(first = false) : p.optional_comma()), read_item(p, items)), ...);
}

// n 2-D points, each after an optional comma; check(i, point, its token, the points so far)
// may reject one with an error.
template <class Check>
std::vector<Vec2> read_points(Parser& p, int n, Check&& check) {
    std::vector<Vec2> pts;
    pts.reserve(std::size_t(n));
    for (int i = 0; i < n; ++i) {
        p.optional_comma();
        const Token at = p.peek();
        const Vec2 v = p.parse_vector2();
        check(i, v, at, pts);
        pts.push_back(v);
    }
    return pts;
}

Geometry parse_sphere(Parser& p, const Token&) {
    Sphere s;
    read_items(p, s.center, s.radius);
    return s;
}

Geometry parse_box(Parser& p, const Token&) {
    Box b;
    read_items(p, b.corner1, b.corner2);
    return b;
}

Geometry parse_cylinder(Parser& p, const Token& kw) {
    Cylinder c;
    read_items(p, c.base, c.cap, c.radius);
    if (c.base == c.cap) p.error(kw, "cylinder with equal base and cap points");
    return c;
}

Geometry parse_cone(Parser& p, const Token& kw) {
    Cone c;
    read_items(p, c.base, c.base_radius, c.cap, c.cap_radius);
    if (c.base == c.cap) p.error(kw, "cone with equal base and cap points");
    return c;
}

Geometry parse_plane(Parser& p, const Token& kw) {
    Plane pl;
    read_items(p, pl.normal, pl.distance);
    if (pl.normal == Vec3(0.0)) p.error(kw, "plane with a zero normal");
    return pl;
}

// quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }
Geometry parse_quadric(Parser& p, const Token&) {
    Quadric q;
    read_items(p, q.squares, q.mixed, q.linear, q.constant);
    return q;
}

Geometry parse_torus(Parser& p, const Token&) {
    Torus t;
    read_items(p, t.major, t.minor);
    return t;
}

Geometry parse_disc(Parser& p, const Token&) {
    Disc d;
    read_items(p, d.center, d.normal, d.radius);
    if (p.accept(',')) d.hole_radius = p.parse_float();
    else if (p.starts_expression(p.peek())) d.hole_radius = p.parse_float();
    return d;
}

Geometry parse_triangle(Parser& p, const Token&) {
    Triangle t;
    read_items(p, t.p[0], t.p[1], t.p[2]);
    return t;
}

Geometry parse_smooth_triangle(Parser& p, const Token&) {
    SmoothTriangle t;
    read_items(p, t.p[0], t.n[0], t.p[1], t.n[1], t.p[2], t.n[2]);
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
    // POV-Ray reads exactly the number of coefficients the order needs, each after an
    // optional comma (Parse_Coeffs), so `1, 0 2` is three coefficients
    const std::size_t want = std::size_t(order + 1) * std::size_t(order + 2) * std::size_t(order + 3) / 6;
    std::vector<double> c;
    while (c.size() < want) {
        if (!c.empty()) p.optional_comma();
        if (p.peek().is('>'))
            p.error(p.peek(), kw.text + " of order " + std::to_string(order) + " needs " + std::to_string(want) +
                                  " coefficients, not " + std::to_string(c.size()));
        c.push_back(p.parse_vector_component());
    }
    if (p.peek().is(','))
        p.error(p.peek(), kw.text + " of order " + std::to_string(order) + " takes " + std::to_string(want) +
                              " coefficients, more are given");
    p.expect('>', ("after the coefficients of " + kw.text).c_str());
    std::size_t n = 0;
    for (int i = order; i >= 0; --i)
        for (int j = order - i; j >= 0; --j)
            for (int k = order - i - j; k >= 0; --k, ++n)
                if (c[n] != 0.0) poly.terms.push_back(PolyTerm{i, j, k, c[n]});
    return poly;
}

// POV-Ray 3.7 accepts orders 2 to 35 (Parse_Poly, MAX_ORDER); so does povtrace's root solver.
int poly_order(Parser& p, const Token&) {
    const int order = p.parse_int("the order of a poly", 2, 35);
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
    s.points = read_points(p, n, [&](int i, const Vec2& v, const Token& at, const std::vector<Vec2>& pts) {
        if (v.x < 0.0 || (i > 1 && i < n - 1 && v.y <= pts.back().y))
            p.error(at, "incorrect point in surface of revolution (a negative radius, or a height not above the "
                        "previous point's)");
        if (i >= 2 && std::abs(v.y - pts[std::size_t(i) - 2].y) < 1e-10)
            p.error(at, "incorrect point in surface of revolution (the same height as the point two before)");
    });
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
            parse_contained_by(p, iso.sphere_container, iso.box_lo, iso.box_hi, iso.center, iso.radius);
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


// [linear_spline | quadratic_spline | cubic_spline | bezier_spline]; false if none follows.
bool spline_keyword(Parser& p, SplineType& t) {
    if (p.accept(Kw::k_linear_spline)) t = SplineType::Linear;
    else if (p.accept(Kw::k_quadratic_spline)) t = SplineType::Quadratic;
    else if (p.accept(Kw::k_cubic_spline)) t = SplineType::Cubic;
    else if (p.accept(Kw::k_bezier_spline)) t = SplineType::Bezier;
    else return false;
    return true;
}

// Checks a spline's point count as POV-Ray does (Parse_Prism / Parse_Lathe); `kind` names the shape.
void check_spline_count(Parser& p, const Token& at, const char* kind, SplineType t, int n, int linear_min,
                        int quadratic_min, int cubic_min) {
    const char* name = t == SplineType::Linear ? "linear" : t == SplineType::Quadratic ? "quadratic" : t == SplineType::Cubic ? "cubic" : nullptr;
    const int need = t == SplineType::Linear ? linear_min : t == SplineType::Quadratic ? quadratic_min : cubic_min;
    if (!name) {
        if (n <= 0 || (n & 3) != 0)
            p.error(at, std::string(kind) + " with Bezier splines must have four points per segment (" + std::to_string(n) + " given)");
        return;
    }
    if (n < need)
        p.error(at, std::string(kind) + " with " + name + " splines must have at least " + std::to_string(need) +
                        " points (" + std::to_string(n) + " given)");
}

// prism { [spline] [linear_sweep | conic_sweep] h1, h2, n, <x, z>... [open] }
Geometry parse_prism(Parser& p, const Token& kw) {
    Prism pr;
    for (;;) {
        if (spline_keyword(p, pr.spline)) continue;
        if (p.accept(Kw::k_linear_sweep)) pr.conic = false;
        else if (p.accept(Kw::k_conic_sweep)) pr.conic = true;
        else break;
    }
    read_items(p, pr.h1, pr.h2);
    p.optional_comma();
    if (pr.h1 > pr.h2) std::swap(pr.h1, pr.h2);
    const Token at = p.peek();
    const int n = p.parse_int("the number of prism points", 0, 100000000);
    check_spline_count(p, at, "a prism", pr.spline, n, 3, 5, 6);
    pr.points = read_points(p, n, [](int, const Vec2&, const Token&, const std::vector<Vec2>&) {});
    if (p.accept(Kw::k_open)) pr.open = true;
    // closed outlines (Parse_Prism): a linear one is closed with a warning, a curved one that
    // is not closed is ignored with a warning, as POV-Ray does
    const auto& P = pr.points;
    constexpr double eps = 1e-10;
    auto same = [&](const Vec2& a, const Vec2& b) { return std::abs(a.x - b.x) < eps && std::abs(a.y - b.y) < eps; };
    bool closed = false;
    Vec2 first(0.0);
    if (pr.spline != SplineType::Bezier) {
        int i = pr.spline == SplineType::Linear ? 1 : 2;
        first = pr.spline == SplineType::Linear ? P[0] : P[1];
        const int skip = pr.spline == SplineType::Linear ? 1 : pr.spline == SplineType::Quadratic ? 2 : 3;
        for (; i < n; ++i) {
            closed = false;
            if (same(first, P[std::size_t(i)])) {
                i += skip;
                if (i < n) first = P[std::size_t(i)];
                closed = true;
            }
        }
    } else {
        closed = true;
        int loop = 0;
        for (int i = 4; i < n; i += 4) {
            if (!same(P[std::size_t(i)], P[std::size_t(i) - 1])) {
                if (!same(P[std::size_t(i) - 1], P[std::size_t(loop)])) {
                    closed = false;
                    break;
                }
                loop = i;
            }
        }
        if (!same(P[std::size_t(n) - 1], P[std::size_t(loop)])) closed = false;
    }
    if (!closed) {
        if (pr.spline == SplineType::Linear) {
            pr.points.push_back(first);
            p.warning(kw, "linear prism not closed; closing it (as POV-Ray does)");
        } else {
            pr.degenerate = true;
            p.warning(kw, "prism not closed; ignoring it (as POV-Ray does)");
        }
    }
    return pr;
}

// lathe { [spline] n, <r, y>... }
Geometry parse_lathe(Parser& p, const Token&) {
    Lathe la;
    spline_keyword(p, la.spline);
    const Token at = p.peek();
    const int n = p.parse_int("the number of lathe points", 0, 100000000);
    check_spline_count(p, at, "a lathe", la.spline, n, 2, 3, 4);
    la.points = read_points(p, n, [&](int i, const Vec2& v, const Token& t, const std::vector<Vec2>&) {
        if (i > 0 && i < n - 1 && v.x < 0.0) p.error(t, "incorrect point in lathe (a negative radius)");
    });
    return la;
}

// blob { threshold t  sphere { c, r, [strength] s }  cylinder { a, b, r, [strength] s }
// component s, r, c ... }: components with their own transforms.
Geometry parse_blob(Parser& p, const Token& kw) {
    Blob b;
    for (;;) {
        if (p.accept(Kw::k_threshold)) {
            b.threshold = p.parse_float();
            continue;
        }
        if (p.accept(Kw::k_component)) {
            BlobComponent c;
            read_items(p, c.strength, c.radius, c.a);
            b.components.push_back(c);
            continue;
        }
        const Token t = p.peek();
        if (!t.is(Kw::k_sphere) && !t.is(Kw::k_cylinder)) break;
        p.next();
        p.expect('{', ("after " + t.text + " in a blob").c_str());
        BlobComponent c;
        c.cylinder = t.is(Kw::k_cylinder);
        if (c.cylinder) read_items(p, c.a, c.b, c.radius);
        else read_items(p, c.a, c.radius);
        p.optional_comma();
        p.accept(Kw::k_strength);
        c.strength = p.parse_float();
        if (c.cylinder && glm::length(c.b - c.a) < 1e-10) p.error(t, "degenerate cylindrical component in blob");
        for (;;) {
            const Token m = p.next();
            if (m.is('}')) break;
            Transform tr;
            if (p.parse_transform_item(m, tr)) {
                c.transform = c.transform.then(tr);
                continue;
            }
            if (m.is(Kw::k_texture) || m.is(Kw::k_pigment) || m.is(Kw::k_finish) || m.is(Kw::k_normal)) {
                p.unsupported(m, "blob component textures");
                p.skip_block(m);
                continue;
            }
            if (m.kind == TokKind::End) p.error(m, "unexpected end of file: missing '}'");
            p.error(m, "unexpected '" + m.text + "' in a blob component");
        }
        b.components.push_back(c);
    }
    if (b.components.empty()) p.error(kw, "a blob needs at least one component (sphere, cylinder or component)");
    return b;
}
}  // namespace

// contained_by { box { <a>, <b> } | sphere { <c>, r } } of isosurface and parametric (after
// the keyword): POV-Ray's Parse_Isosurface / Parse_Parametric container.
void parse_contained_by(Parser& p, bool& sphere, Vec3& box_lo, Vec3& box_hi, Vec3& center, double& radius) {
    p.expect('{', "after contained_by");
    const Token s = p.next();
    if (s.is(Kw::k_box)) {
        p.expect('{', "after box");
        const Vec3 a = p.parse_vector3();
        p.optional_comma();
        const Vec3 b = p.parse_vector3();
        p.expect('}', "to close the box");
        sphere = false;
        box_lo = glm::min(a, b);
        box_hi = glm::max(a, b);
    } else if (s.is(Kw::k_sphere)) {
        p.expect('{', "after sphere");
        center = p.parse_vector3();
        p.optional_comma();
        radius = std::abs(p.parse_float());
        p.expect('}', "to close the sphere");
        sphere = true;
    } else {
        p.error(s, "contained_by takes a box or a sphere");
    }
    p.expect('}', "to close contained_by");
}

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
        case Kw::k_prism: return parse_prism;
        case Kw::k_lathe: return parse_lathe;
        case Kw::k_height_field: return parse_height_field;
        case Kw::k_blob: return parse_blob;
        case Kw::k_julia_fractal: return parse_julia_fractal;
        case Kw::k_bicubic_patch: return parse_bicubic_patch;
        case Kw::k_parametric: return parse_parametric;
        case Kw::k_sphere_sweep: return parse_sphere_sweep;
        case Kw::k_ovus: return parse_ovus;
        default: return nullptr;
    }
}

bool unsupported_shape_keyword(Kw k) {
    switch (k) {
        case Kw::k_light_group:
            return true;
        default: return false;
    }
}

}  // namespace pov::parse
