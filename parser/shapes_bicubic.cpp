// bicubic_patch { ... } (POV-Ray 3.7 parser/parse.cpp, Parse_Bicubic_Patch; docs/shapes.md).
#include <cmath>

#include "parser/shapes.hpp"

namespace pov::parse {

Geometry parse_bicubic_patch(Parser& p, const Token& kw) {
    BicubicPatch b;
    b.type = -1;
    Token type_at = kw;
    for (;;) {
        const Token t = p.next();
        if (t.is(Kw::k_type)) {
            type_at = p.peek();
            b.type = p.whole(p.parse_float(), type_at, "the type of a bicubic_patch", -1000000, 1000000);
        } else if (t.is(Kw::k_flatness)) {
            b.flatness = p.parse_float();
        } else if (t.is(Kw::k_u_steps)) {
            b.u_steps = p.parse_int("u_steps", -1000000, 1000000);
        } else if (t.is(Kw::k_v_steps)) {
            b.v_steps = p.parse_int("v_steps", -1000000, 1000000);
        } else if (t.is(Kw::k_accuracy)) {
            (void)p.parse_float();  // read by POV-Ray 3.7, used by none of its patch types
        } else if (t.is(Kw::k_uv_vectors)) {
            for (int k = 0; k < 4; ++k) {
                if (k) p.optional_comma();
                b.st[k] = p.parse_vector2();
            }
            break;
        } else if (t.kind == TokKind::Number) {
            // the old form: type [flatness] u_steps v_steps as bare numbers
            p.unget(t);
            p.warning_once("bicubic_numbers", t, "should use keywords for bicubic parameters");
            type_at = p.peek();
            b.type = p.whole(p.parse_float(), type_at, "the type of a bicubic_patch", -1000000, 1000000);
            p.optional_comma();
            if (b.type == 2 || b.type == 3) {
                b.flatness = p.parse_float();
                p.optional_comma();
            } else {
                b.flatness = 0.1;
            }
            b.u_steps = int(p.parse_float());
            p.optional_comma();
            b.v_steps = int(p.parse_float());
            break;
        } else {
            p.unget(t);
            break;
        }
    }
    if (b.type > 1) {
        p.warning(type_at, "patch type no longer supported, using type 1 (as POV-Ray does)");
        b.type = 1;
    }
    if (b.type < 0) p.error(type_at, "undefined bicubic patch type (type 0 or 1 is needed)");
    // POV-Ray subdivides to depth max(u_steps, v_steps); more than 10 levels is millions of
    // triangles, so povtrace stops there
    const Token steps_at = p.peek();
    if (b.u_steps > 10 || b.v_steps > 10) p.error(steps_at, "bicubic_patch u_steps and v_steps go up to 10");
    p.optional_comma();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            if (i || j) p.optional_comma();
            b.p[i][j] = p.parse_vector3();
        }
    return b;
}

}  // namespace pov::parse
