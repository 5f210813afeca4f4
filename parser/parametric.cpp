// parametric { function {fx}, function {fy}, function {fz}  <u1, v1>, <u2, v2>  items... }
// (POV-Ray 3.7 parser/parse.cpp, Parse_Parametric): the three functions and the uv rectangle
// first, then accuracy, max_gradient, precompute depth, x, y, z and contained_by in any order.
#include "parser/shapes.hpp"

namespace pov::parse {

Geometry parse_parametric(Parser& p, const Token& kw) {
    Parametric g;
    for (int k = 0; k < 3; ++k) {
        if (k) p.optional_comma();
        const Token t = p.next();
        std::shared_ptr<const FunctionVal> f;
        if (t.is(Kw::k_function)) {
            f = p.parse_function(t);
        } else if (t.kind == TokKind::Ident && t.sym && std::holds_alternative<std::shared_ptr<const FunctionVal>>(t.sym->data)) {
            f = std::get<std::shared_ptr<const FunctionVal>>(t.sym->data);
        } else {
            p.error(t, "expected the parametric's " + std::string(k == 0 ? "x" : k == 1 ? "y" : "z") + " function");
        }
        if (!f->unsupported.empty()) p.unsupported(t, f->unsupported, " (in a parametric function)");
        if (f->fn->components() != 1 || f->fn->arity() < 2)
            p.error(t, "a parametric needs float functions of u and v");
        g.f[k] = f->fn;
    }
    Vec2 a = p.parse_vector2();
    p.optional_comma();
    Vec2 b = p.parse_vector2();
    g.uv_lo = glm::min(a, b);
    g.uv_hi = glm::max(a, b);
    for (;;) {
        const Token t = p.peek();
        if (t.is(Kw::k_accuracy)) {
            p.next();
            g.accuracy = p.parse_float();
        } else if (t.is(Kw::k_max_gradient)) {
            p.next();
            g.max_gradient = p.parse_float();
        } else if (t.is(Kw::k_precompute)) {
            p.next();
            const Token at = p.peek();
            const double depth = p.parse_float();
            if (!(depth >= 1 && depth <= 20)) p.error(at, "precompute: the depth must be 1 to 20");
            g.precompute_depth = int(depth);
            const Kw axes[3] = {Kw::k_x, Kw::k_y, Kw::k_z};
            for (int k = 0; k < 3; ++k) {
                p.optional_comma();
                if (p.accept(axes[k])) g.precompute[k] = true;
            }
        } else if (t.is(Kw::k_contained_by)) {
            p.next();
            parse_contained_by(p, g.sphere_container, g.box_lo, g.box_hi, g.center, g.radius);
        } else {
            break;
        }
    }
    if (!(g.accuracy > 0.0)) p.error(kw, "a parametric's accuracy must be positive");
    if (!(g.max_gradient > 0.0)) p.error(kw, "a parametric's max_gradient must be positive");
    return g;
}

}  // namespace pov::parse
