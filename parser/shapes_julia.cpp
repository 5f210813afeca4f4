// julia_fractal { <c> items... } (POV-Ray 3.7 parser/parse.cpp, Parse_Julia_Fractal; the
// rules are in docs/shapes.md).
#include <cmath>

#include "parser/shapes.hpp"

namespace pov::parse {

namespace {
Vec4 vector4(Parser& p) {
    const VecVal v = p.parse_vector_val();
    return Vec4(v.c[0], v.c[1], v.c[2], v.c[3]);
}

bool julia_function(Kw k, JuliaFunc& f) {
    switch (k) {
        case Kw::k_exp: f = JuliaFunc::Exp; return true;
        case Kw::k_ln: f = JuliaFunc::Ln; return true;
        case Kw::k_sin: f = JuliaFunc::Sin; return true;
        case Kw::k_asin: f = JuliaFunc::ASin; return true;
        case Kw::k_cos: f = JuliaFunc::Cos; return true;
        case Kw::k_acos: f = JuliaFunc::ACos; return true;
        case Kw::k_tan: f = JuliaFunc::Tan; return true;
        case Kw::k_atan: f = JuliaFunc::ATan; return true;
        case Kw::k_sinh: f = JuliaFunc::Sinh; return true;
        case Kw::k_asinh: f = JuliaFunc::ASinh; return true;
        case Kw::k_cosh: f = JuliaFunc::Cosh; return true;
        case Kw::k_acosh: f = JuliaFunc::ACosh; return true;
        case Kw::k_tanh: f = JuliaFunc::Tanh; return true;
        case Kw::k_atanh: f = JuliaFunc::ATanh; return true;
        case Kw::k_sqr: f = JuliaFunc::Sqr; return true;
        case Kw::k_cube: f = JuliaFunc::Cube; return true;
        case Kw::k_reciprocal: f = JuliaFunc::Reciprocal; return true;
        default: return false;
    }
}
}  // namespace

Geometry parse_julia_fractal(Parser& p, const Token& kw) {
    JuliaFractal j;
    j.c = vector4(p);
    Token func_at = kw;
    for (;;) {
        const Token t = p.next();
        JuliaFunc f;
        if (t.is(Kw::k_max_iteration)) {
            const double n = std::floor(p.parse_float());
            j.max_iteration = !(n >= 1.0) ? 1 : n > 1e6 ? 1000000 : int(n);
        } else if (t.is(Kw::k_slice)) {
            const Token at = p.peek();
            Vec4 s = vector4(p);
            p.optional_comma();
            j.slice_dist = p.parse_float();
            const double len2 = glm::dot(s, s);
            if (!(std::abs(len2) >= 1e-10)) p.error(at, "slice vector is zero");
            if (!(std::abs(s.w) >= 1e-10)) p.error(at, "slice t component is zero");
            j.slice = s / std::sqrt(len2);
        } else if (t.is(Kw::k_precision)) {
            const double v = p.parse_float();
            j.step = 1.0 / (v < 1.0 || !std::isfinite(v) ? 1.0 : v);
        } else if (t.is(Kw::k_pwr)) {
            j.func = JuliaFunc::Pwr;
            func_at = t;
            p.expect('(', "after pwr");
            j.exponent.x = p.parse_float();
            p.expect(',', "between the exponents of pwr");
            j.exponent.y = p.parse_float();
            p.expect(')', "after the exponents of pwr");
        } else if (t.kind == TokKind::Keyword && julia_function(t.kw, f)) {
            j.func = f;
            func_at = t;
        } else if (t.is(Kw::k_hypercomplex)) {
            j.hypercomplex = true;
        } else if (t.is(Kw::k_quaternion)) {
            j.hypercomplex = false;
        } else {
            p.unget(t);
            break;
        }
    }
    if (!j.hypercomplex && j.func != JuliaFunc::Sqr && j.func != JuliaFunc::Cube)
        p.error(func_at, "illegal function: quaternion only supports sqr and cube");
    return j;
}

}  // namespace pov::parse
