// Expressions: floats, vectors, colours, strings and identifiers, read with the precedence
// ladder shared with function bodies (parser/precedence_ladder.hpp).
#include <cmath>
#include <cstdio>

#include "parser/parser.hpp"
#include "parser/precedence_ladder.hpp"

namespace pov::parse {

namespace {
thread_local bool g_in_vector = false;  // inside < >: a bare '>' closes the vector

struct InVector {
    bool saved;
    explicit InVector(bool v) : saved(g_in_vector) { g_in_vector = v; }
    ~InVector() { g_in_vector = saved; }
};


VecVal promote(double f) {
    VecVal v;
    v.c = {f, f, f, f, f};
    v.n = 0;  // "any size": takes the size of the other operand
    return v;
}

double srgb_decode(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
}  // namespace

std::string with_article(const char* noun) {
    const char c = noun[0];
    const bool vowel = c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u';
    return std::string(vowel ? "an " : "a ") + noun;
}

// The name of each kind of value, for messages. Chosen by type, not by variant position: a new
// alternative of Val that is not named here fails to compile.
template <typename T>
constexpr bool kUnnamed = true;
template <typename T>
constexpr const char* val_name() {
    if constexpr (std::is_same_v<T, double>) return "float";
    else if constexpr (std::is_same_v<T, std::string>) return "string";
    else if constexpr (std::is_same_v<T, std::shared_ptr<ArrayVal>>) return "array";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const Pigment>>) return "pigment";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const Finish>>) return "finish";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const NormalPerturbation>>) return "normal";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const Texture>>) return "texture";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const Interior>>) return "interior";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const MaterialVal>>) return "material";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const ObjectVal>>) return "object";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const Transform>>) return "transform";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const CameraSpec>>) return "camera";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const MacroDef>>) return "macro";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const ColorMap>>) return "color_map";
    else if constexpr (std::is_same_v<T, std::shared_ptr<FileVal>>) return "file identifier";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const FunctionVal>>) return "function";
    else if constexpr (std::is_same_v<T, std::shared_ptr<const Media>>) return "media";
    else static_assert(!kUnnamed<T>, "give this kind of value a name");
}

const char* type_name(const Val& v) {
    return std::visit(
        [](const auto& x) -> const char* {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, VecVal>) return x.color ? "color" : "vector";
            else if constexpr (std::is_same_v<T, std::shared_ptr<const UnsupportedVal>>) return x->what.c_str();
            else if constexpr (std::is_same_v<T, std::shared_ptr<const AtmosphereVal>>) {
                if (std::holds_alternative<SkySphere>(x->item)) return "sky_sphere";
                return std::holds_alternative<Fog>(x->item) ? "fog" : "rainbow";
            }
            else if constexpr (std::is_same_v<T, std::shared_ptr<const BlendMapVal>>) {
                switch (x->kind) {
                    case BlendMapVal::Kind::Pigment: return "pigment_map";
                    case BlendMapVal::Kind::Normal: return "normal_map";
                    case BlendMapVal::Kind::Texture: return "texture_map";
                    case BlendMapVal::Kind::Slope: return "slope_map";
                }
                return "map";
            }
            else return val_name<T>();
        },
        v);
}

double Parser::to_float(const Val& v, const Token& where) const {
    if (const double* d = std::get_if<double>(&v)) return *d;
    error(where, std::string("expected a float, found ") + with_article(type_name(v)));
}

VecVal Parser::to_vec(const Val& v, const Token& where) const {
    if (const double* d = std::get_if<double>(&v)) return promote(*d);
    if (const VecVal* vv = std::get_if<VecVal>(&v)) return *vv;
    error(where, std::string("expected a float or vector, found ") + with_article(type_name(v)));
}

std::string Parser::to_string(const Val& v, const Token& where) const {
    if (const std::string* s = std::get_if<std::string>(&v)) return *s;
    error(where, std::string("expected a string, found ") + with_article(type_name(v)));
}

Val Parser::parse_expression() {
    DepthGuard guard(*this, peek());
    return parse_ternary();
}

int Parser::parse_int(const char* what, long long lo, long long hi) {
    const Token at = peek();
    const double v = parse_float();
    return whole(v, at, what, lo, hi);
}

int Parser::whole(double v, const Token& at, const char* what, long long lo, long long hi) const {
    if (!(v >= double(lo) && v <= double(hi))) {  // also false for NaN
        char shown[32];
        std::snprintf(shown, sizeof shown, "%.6g", v);
        error(at, std::string(what) + " must be from " + std::to_string(lo) + " to " + std::to_string(hi) +
                      ", not " + shown);
    }
    // POV-Ray truncates fractional counts and indices.
    return static_cast<int>(v);
}

double Parser::parse_float() {
    const Token where = peek();
    return to_float(parse_expression(), where);
}

double Parser::parse_vector_component() {
    InVector iv(true);
    RelationsScope rel(*this, false);
    const Token where = peek();
    DepthGuard guard(*this, where);
    return to_float(parse_ternary(), where);
}

VecVal Parser::parse_vector_val() {
    const Token where = peek();
    VecVal v = to_vec(parse_expression(), where);
    if (v.n == 0) v.n = 3;
    return v;
}

Vec3 Parser::parse_vector3() {
    const VecVal v = parse_vector_val();
    return Vec3(v.c[0], v.c[1], v.n >= 3 ? v.c[2] : 0.0);
}

Vec2 Parser::parse_vector2() {
    const VecVal v = parse_vector_val();
    return Vec2(v.c[0], v.c[1]);
}

std::string Parser::parse_string() {
    // No lookahead after a complete string: #include must not read past its name.
    Token t = next();
    if (t.kind == TokKind::String) return t.text;
    if (t.kind == TokKind::Ident && t.sym && std::holds_alternative<std::string>(t.sym->data))
        return std::get<std::string>(t.sym->data);
    if (t.kind == TokKind::Keyword) {
        const Val v = parse_builtin(t);
        return to_string(v, t);
    }
    if (t.kind == TokKind::Ident && !t.sym) error(t, "undefined identifier '" + t.text + "'");
    error(t, "expected a string");
}

bool Parser::starts_expression(const Token& t) {
    switch (t.kind) {
        case TokKind::Number: return true;
        case TokKind::Punct: return t.op == '(' || t.op == '<' || t.op == '-' || t.op == '+' || t.op == '!';
        case TokKind::Ident: {
            if (!t.sym) return true;  // let the expression report it
            const Val& v = t.sym->data;
            return std::holds_alternative<double>(v) || std::holds_alternative<VecVal>(v) ||
                   std::holds_alternative<std::shared_ptr<const MacroDef>>(v) ||
                   std::holds_alternative<std::shared_ptr<const FunctionVal>>(v) ||
                   std::holds_alternative<std::shared_ptr<ArrayVal>>(v);
        }
        case TokKind::Keyword:
            switch (t.kw) {
                case Kw::k_x: case Kw::k_y: case Kw::k_z: case Kw::k_t: case Kw::k_u: case Kw::k_v:
                case Kw::k_pi: case Kw::k_tau: case Kw::k_true: case Kw::k_false: case Kw::k_yes: case Kw::k_no:
                case Kw::k_on: case Kw::k_off: case Kw::k_clock: case Kw::k_clock_delta: case Kw::k_clock_on:
                case Kw::k_image_width: case Kw::k_image_height: case Kw::k_version: case Kw::k_frame_number:
                case Kw::k_initial_clock: case Kw::k_final_clock: case Kw::k_initial_frame: case Kw::k_final_frame:
                case Kw::k_abs: case Kw::k_acos: case Kw::k_asin: case Kw::k_atan: case Kw::k_atan2: case Kw::k_ceil:
                case Kw::k_cos: case Kw::k_cosh: case Kw::k_sinh: case Kw::k_tanh: case Kw::k_acosh: case Kw::k_asinh:
                case Kw::k_atanh: case Kw::k_degrees: case Kw::k_radians: case Kw::k_div: case Kw::k_exp:
                case Kw::k_floor: case Kw::k_int: case Kw::k_ln: case Kw::k_log: case Kw::k_max: case Kw::k_min:
                case Kw::k_mod: case Kw::k_pow: case Kw::k_sin: case Kw::k_sqrt: case Kw::k_tan: case Kw::k_vlength:
                case Kw::k_vnormalize: case Kw::k_vdot: case Kw::k_vcross: case Kw::k_vrotate:
                case Kw::k_vaxis_rotate: case Kw::k_rand: case Kw::k_seed: case Kw::k_select: case Kw::k_strlen:
                case Kw::k_val: case Kw::k_asc: case Kw::k_file_exists: case Kw::k_defined:
                case Kw::k_dimension_size: case Kw::k_dimensions: case Kw::k_strcmp:
                    return true;
                default: return false;
            }
        default: return false;
    }
}

bool Parser::starts_color(const Token& t) {
    if (t.kind == TokKind::Keyword) {
        switch (t.kw) {
            case Kw::k_color: case Kw::k_colour: case Kw::k_rgb: case Kw::k_rgbf: case Kw::k_rgbt:
            case Kw::k_rgbft: case Kw::k_srgb: case Kw::k_srgbf: case Kw::k_srgbt: case Kw::k_srgbft:
            case Kw::k_red: case Kw::k_green: case Kw::k_blue: case Kw::k_filter: case Kw::k_transmit:
                return true;
            default: break;
        }
    }
    return starts_expression(t);
}

double Parser::optional_float(double fallback) {
    if (!starts_expression(peek())) return fallback;
    return parse_float();
}

bool Parser::optional_bool() {
    const Token& t = peek();
    if (t.kind == TokKind::Number || t.is(Kw::k_on) || t.is(Kw::k_off) || t.is(Kw::k_true) || t.is(Kw::k_false) ||
        t.is(Kw::k_yes) || t.is(Kw::k_no) || t.is('(') || t.is('!') ||
        (t.kind == TokKind::Ident && t.sym && std::holds_alternative<double>(t.sym->data)))
        return parse_float() != 0.0;
    return true;
}

// The SDL operand builder of the shared precedence ladder (parser/precedence_ladder.hpp):
// each operator is evaluated as soon as both operands are read.
struct SdlLadderOps {
    using Value = Val;
    static constexpr bool kOneLogicLevel = true;  // POV-Ray 3.7's Parse_Logical: | and & alike
    Parser& p;

    Parser& parser() { return p; }
    bool relations_on() const { return p.relations_; }
    bool ternary_on() const { return true; }

    bool relation_continues(const Val& a, const Token& t) const {
        // Relations compare floats, and strings with strings (byte by byte, as POV-Ray 3.7's
        // `#if (File != "")`); after a vector, '<' starts the next vector (`<1,2,3> <4,5,6>`
        // with the comma left out, as POV-Ray allows).
        if (!std::holds_alternative<std::string>(a) && !std::holds_alternative<double>(a)) return false;
        if (t.op == '>' && g_in_vector) return false;
        if (t.op == '<' && p.no_less_than_) return false;  // a slope_map value before its <h, s>
        return true;
    }

    Val condition(const Token& q, Val c) { return p.to_float(c, q) != 0.0 ? 1.0 : 0.0; }
    Val choose(const Token&, Val c, Val a, Val b) { return std::get<double>(c) != 0.0 ? a : b; }

    Val logical(const Token& op, Val a, Val b) {
        const bool x = p.to_float(a, op) != 0.0, y = p.to_float(b, op) != 0.0;
        return (op.op == '|' ? (x || y) : (x && y)) ? 1.0 : 0.0;
    }

    Val relation(const Token& t, Val a, Val b) {
        const char op = t.op;
        if (std::holds_alternative<std::string>(a)) {
            if (!std::holds_alternative<std::string>(b)) p.error(t, "a string can only be compared with a string");
            const int c = std::get<std::string>(a).compare(std::get<std::string>(b));
            return (op == '<' ? c < 0 : op == 'l' ? c <= 0 : op == '=' ? c == 0 : op == 'n' ? c != 0 : op == 'g' ? c >= 0 : c > 0)
                       ? 1.0
                       : 0.0;
        }
        const double x = p.to_float(a, t), y = p.to_float(b, t);
        bool r = false;
        switch (op) {
            case '<': r = x < y; break;
            case 'l': r = x <= y; break;
            case '=': r = x == y; break;
            case 'n': r = x != y; break;
            case 'g': r = x >= y; break;
            case '>': r = x > y; break;
        }
        return r ? 1.0 : 0.0;
    }

    Val arithmetic(const Token& t, Val a, Val b) {
        if (t.op == '+' || t.op == '-') {
            const bool plus = t.op == '+';
            if (std::holds_alternative<double>(a) && std::holds_alternative<double>(b)) {
                const double x = std::get<double>(a), y = std::get<double>(b);
                return plus ? x + y : x - y;
            }
            VecVal u = p.to_vec(a, t), w = p.to_vec(b, t);
            VecVal r;
            r.n = std::max(u.n, w.n);
            r.color = u.color || w.color;
            // a shorter vector is padded with zeros (a float fills every component)
            for (int i = 0; i < 5; ++i) {
                const double ui = (u.n == 0 || i < u.n) ? u.c[static_cast<std::size_t>(i)] : 0.0;
                const double wi = (w.n == 0 || i < w.n) ? w.c[static_cast<std::size_t>(i)] : 0.0;
                r.c[static_cast<std::size_t>(i)] = plus ? ui + wi : ui - wi;
            }
            return r;
        }
        const bool mul = t.op == '*';
        auto divide = [&](double x, double y) {
            if (y == 0.0) {
                p.warning(t, "division by zero");
                return HUGE_VAL;
            }
            return x / y;
        };
        if (std::holds_alternative<double>(a) && std::holds_alternative<double>(b)) {
            const double x = std::get<double>(a), y = std::get<double>(b);
            return mul ? x * y : divide(x, y);
        }
        VecVal u = p.to_vec(a, t), w = p.to_vec(b, t);
        VecVal r;
        r.n = std::max(u.n, w.n);
        r.color = u.color || w.color;
        for (int i = 0; i < 5; ++i) {
            const std::size_t k = static_cast<std::size_t>(i);
            const bool in = r.n == 0 || i < r.n;
            const double ui = (u.n == 0 || i < u.n) ? u.c[k] : 0.0;
            const double wi = (w.n == 0 || i < w.n) ? w.c[k] : 0.0;
            r.c[k] = mul ? ui * wi : (in ? divide(ui, wi) : 0.0);
        }
        return r;
    }

    bool unary_operator(const Token& t, bool) const { return t.is('-') || t.is('+') || t.is('!'); }

    Val unary(const Token& t, Val v) {
        if (t.op == '+') return v;
        if (t.op == '!') return p.to_float(v, t) == 0.0 ? 1.0 : 0.0;
        if (const double* d = std::get_if<double>(&v)) return -*d;
        VecVal w = p.to_vec(v, t);
        for (auto& c : w.c) c = -c;
        return w;
    }

    Val operand() { return p.parse_postfix(); }
};

Val Parser::parse_ternary() {
    SdlLadderOps ops{*this};
    return PrecedenceLadder<SdlLadderOps>(ops).ternary();
}

Val Parser::parse_additive() {
    SdlLadderOps ops{*this};
    return PrecedenceLadder<SdlLadderOps>(ops).additive();
}

Val Parser::parse_postfix() {
    Val v = parse_primary();
    for (;;) {
        const Token& p = peek();
        if (p.is('.')) {
            next();
            Token name = next();
            v = member(v, name);
        } else if (p.is('[') && std::holds_alternative<std::shared_ptr<ArrayVal>>(v)) {
            const Token open = next();
            const auto arr = std::get<std::shared_ptr<ArrayVal>>(v);
            std::size_t flat = 0;
            for (std::size_t d = 0; d < arr->dims.size(); ++d) {
                if (d > 0) expect('[', "for the next array index");
                double fi;
                const Token index_at = peek();
                {
                    InVector iv(false);
                    RelationsScope rel(*this, false);
                    fi = parse_float();
                }
                expect(']', "after an array index");
                const int i = whole(fi, index_at, "an array index", 0, 2147483647);
                if (i < 0 || i >= arr->dims[d])
                    error(open, "array index " + std::to_string(i) + " out of range (size " +
                                    std::to_string(arr->dims[d]) + ")");
                flat = flat * static_cast<std::size_t>(arr->dims[d]) + static_cast<std::size_t>(i);
            }
            if (!arr->items[flat]) error(open, "array element is not initialised");
            v = arr->items[flat]->data;
        } else {
            return v;
        }
    }
}

Val Parser::member(const Val& v, const Token& name) {
    VecVal w = to_vec(v, name);
    auto comp = [&](int i) -> Val {
        if (w.n != 0 && i >= w.n && !w.color) error(name, "the vector has no ." + name.text + " component");
        return w.c[static_cast<std::size_t>(i)];
    };
    if (name.kind == TokKind::Keyword) {
        switch (name.kw) {
            case Kw::k_x: case Kw::k_u: case Kw::k_red: return comp(0);
            case Kw::k_y: case Kw::k_v: case Kw::k_green: return comp(1);
            case Kw::k_z: case Kw::k_blue: return comp(2);
            case Kw::k_t: case Kw::k_filter: return comp(3);
            case Kw::k_transmit: return comp(4);
            case Kw::k_gray: case Kw::k_grey: return grey(RGB(w.c[0], w.c[1], w.c[2]));
            case Kw::k_hf: return w.c[0];
            default: break;
        }
    }
    error(name, "unknown component '." + name.text + "'");
}

Val Parser::parse_vector_literal(const Token& open) {
    InVector iv(true);
    RelationsScope rel(*this, false);
    VecVal v;
    v.n = 0;
    for (;;) {
        if (peek().is('>') && v.n >= 2) break;  // trailing comma: <0,0,0,>
        if (v.n >= 5) error(peek(), "a vector has at most 5 components");
        const Token at = peek();
        v.c[static_cast<std::size_t>(v.n++)] = to_float(parse_ternary(), at);
        Token sep = next();
        if (sep.is('>')) break;
        if (!sep.is(',')) {
            // POV-Ray also reads `<4 0 0>`: the comma is optional
            if (!starts_expression(sep)) error(sep, "expected ',' or '>' in a vector");
            unget(sep);
            continue;
        }
        if (peek().is('>')) {
            next();
            break;
        }
    }
    if (v.n < 2) error(open, "a vector needs at least 2 components");
    return v;
}

// rgb rgbf rgbt rgbft (and the srgb forms): a float or vector expression follows.
Val Parser::parse_color_keyword(const Token& kw) {
    const Token at = peek();
    Val operand;
    {
        InVector iv(g_in_vector);
        operand = parse_additive();
    }
    VecVal in = to_vec(operand, at);
    VecVal out;
    out.n = 5;
    out.color = true;
    const bool from_float = in.n == 0;
    out.c[0] = in.c[0];
    out.c[1] = in.c[1];
    out.c[2] = in.n == 2 ? 0.0 : in.c[2];
    auto need = [&](int n) {
        if (!from_float && in.n < n)
            error(at, std::string(kw.text) + " needs a vector of " + std::to_string(n) + " components");
    };
    bool srgb = false;
    switch (kw.kw) {
        case Kw::k_srgb: srgb = true; [[fallthrough]];
        case Kw::k_rgb: need(3); break;
        case Kw::k_srgbf: srgb = true; [[fallthrough]];
        case Kw::k_rgbf: need(4); out.c[3] = in.c[3]; break;
        case Kw::k_srgbt: srgb = true; [[fallthrough]];
        case Kw::k_rgbt: need(4); out.c[4] = in.c[3]; break;
        case Kw::k_srgbft: srgb = true; [[fallthrough]];
        case Kw::k_rgbft: need(5); out.c[3] = in.c[3]; out.c[4] = in.c[4]; break;
        default: break;
    }
    if (srgb) {
        const double g = scene_.settings.assumed_gamma.value_or(1.0);
        for (int i = 0; i < 3; ++i) {
            double c = srgb_decode(out.c[static_cast<std::size_t>(i)]);
            if (g != 1.0 && g > 0.0) c = std::pow(c, 1.0 / g);  // into the working gamma
            out.c[static_cast<std::size_t>(i)] = c;
        }
    }
    return out;
}

// color/colour, rgb..., red/green/blue/filter/transmit, or any colour expression,
// followed by optional component overrides (`color Red filter 0.5`).
RGBFT Parser::parse_color() {
    VecVal c;
    c.n = 5;
    c.color = true;
    bool any = false;
    accept(Kw::k_color) || accept(Kw::k_colour);
    for (;;) {
        const Token& p = peek();
        if (p.kind == TokKind::Keyword) {
            int comp = -1;
            switch (p.kw) {
                case Kw::k_red: comp = 0; break;
                case Kw::k_green: comp = 1; break;
                case Kw::k_blue: comp = 2; break;
                case Kw::k_filter: comp = 3; break;
                case Kw::k_alpha:  // POV-Ray 1 name of filter (parstxtr.cpp: "Keyword ALPHA discontinued")
                    warning_once("alpha", p, "'alpha' is old syntax for filter (read as filter, as POV-Ray does)");
                    comp = 3;
                    break;
                case Kw::k_transmit: comp = 4; break;
                case Kw::k_rgb: case Kw::k_rgbf: case Kw::k_rgbt: case Kw::k_rgbft: case Kw::k_srgb:
                case Kw::k_srgbf: case Kw::k_srgbt: case Kw::k_srgbft: {
                    if (any) goto done;
                    const Token kw = next();
                    const Val v = parse_color_keyword(kw);
                    c = std::get<VecVal>(v);
                    any = true;
                    continue;
                }
                default: break;
            }
            if (comp >= 0) {
                next();
                c.c[static_cast<std::size_t>(comp)] = parse_float();
                any = true;
                continue;
            }
        }
        if (any || !starts_expression(p)) break;
        const Token at = p;
        const VecVal v = to_vec(parse_additive(), at);
        for (int i = 0; i < 5; ++i)
            c.c[static_cast<std::size_t>(i)] = (v.n == 0 || i < v.n) ? v.c[static_cast<std::size_t>(i)] : 0.0;
        any = true;
    }
done:
    if (!any) error(peek(), "expected a color");
    return RGBFT(RGB(c.c[0], c.c[1], c.c[2]), c.c[3], c.c[4]);
}

Val Parser::parse_primary() {
    Token t = next();
    switch (t.kind) {
        case TokKind::Number: return t.number;
        case TokKind::String: return t.text;
        case TokKind::Punct:
            if (t.op == '(') {
                DepthGuard guard(*this, t);
                InVector iv(false);
                RelationsScope rel(*this, true);
                Val v = parse_ternary();
                expect(')', "to close '('");
                return v;
            }
            if (t.op == '<') {
                DepthGuard guard(*this, t);
                return parse_vector_literal(t);
            }
            break;
        case TokKind::Ident:
            if (!t.sym) error(t, "undefined identifier '" + t.text + "'");
            if (auto* f = std::get_if<std::shared_ptr<const FunctionVal>>(&t.sym->data)) {
                if (peek().is('(')) {
                    const auto keep = *f;  // the call may redeclare the identifier
                    return call_function(*keep, t);
                }
                return t.sym->data;
            }
            if (auto* u = std::get_if<std::shared_ptr<const UnsupportedVal>>(&t.sym->data)) {
                unsupported(t, (*u)->what, " ('" + t.text + "' is a " + (*u)->what + ")");
                if (peek().is('(')) skip_parenthesised(t);  // check mode: a call gives 0
                return 0.0;
            }
            return t.sym->data;
        case TokKind::Keyword:
            switch (t.kw) {
                case Kw::k_x: { VecVal v; v.c[0] = 1; return v; }
                case Kw::k_y: { VecVal v; v.c[1] = 1; return v; }
                case Kw::k_z: { VecVal v; v.c[2] = 1; return v; }
                case Kw::k_t: { VecVal v; v.n = 4; v.c[3] = 1; return v; }
                case Kw::k_u: { VecVal v; v.n = 2; v.c[0] = 1; return v; }
                case Kw::k_v: { VecVal v; v.n = 2; v.c[1] = 1; return v; }
                case Kw::k_pi: return 3.14159265358979323846;
                case Kw::k_tau: return 2.0 * 3.14159265358979323846;
                case Kw::k_true: case Kw::k_yes: case Kw::k_on: return 1.0;
                case Kw::k_false: case Kw::k_no: case Kw::k_off: return 0.0;
                case Kw::k_clock: return options_.clock;
                case Kw::k_clock_delta: return options_.clock_delta;
                case Kw::k_clock_on: return options_.clock_on ? 1.0 : 0.0;
                case Kw::k_initial_clock: return options_.initial_clock;
                case Kw::k_final_clock: return options_.final_clock;
                case Kw::k_frame_number: return options_.frame_number;
                case Kw::k_initial_frame: return options_.initial_frame;
                case Kw::k_final_frame: return options_.final_frame;
                case Kw::k_image_width: return static_cast<double>(options_.image_width);
                case Kw::k_image_height: return static_cast<double>(options_.image_height);
                case Kw::k_version: return scene_.version;
                case Kw::k_input_file_name: return sources_.empty() ? std::string() : sources_.front().file->name;
                case Kw::k_rgb: case Kw::k_rgbf: case Kw::k_rgbt: case Kw::k_rgbft: case Kw::k_srgb:
                case Kw::k_srgbf: case Kw::k_srgbt: case Kw::k_srgbft:
                    return parse_color_keyword(t);
                case Kw::k_color: case Kw::k_colour: case Kw::k_red: case Kw::k_green: case Kw::k_blue:
                case Kw::k_filter: case Kw::k_transmit: {
                    unget(t);
                    const RGBFT c = parse_color();
                    VecVal v;
                    v.n = 5;
                    v.color = true;
                    v.c = {c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit};
                    return v;
                }
                case Kw::k_array: return parse_array_decl(t);
                case Kw::k_function: return parse_function(t);
                default: return parse_builtin(t);
            }
        default: break;
    }
    if (t.kind == TokKind::End) error(t, "unexpected end of file in an expression");
    error(t, "expected an expression, found '" + (t.kind == TokKind::Punct ? std::string(1, t.op) : t.text) + "'");
}

// array[d1][d2]... [{ initialisers }]
Val Parser::parse_array_decl(const Token& kw) {
    auto a = std::make_shared<ArrayVal>();
    while (peek().is('[')) {
        next();
        double n;
        {
            InVector iv(false);
            RelationsScope rel(*this, false);
            n = parse_float();
        }
        expect(']', "after an array size");
        if (!(n >= 1 && n <= 1e8)) error(kw, "invalid array size");  // NaN too
        a->dims.push_back(static_cast<int>(n));
    }
    if (a->dims.empty()) error(kw, "expected '[' size ']' after array");
    std::size_t total = 1;
    for (int d : a->dims) {
        total *= static_cast<std::size_t>(d);
        if (total > 100000000) error(kw, "array too large");
    }
    a->items.resize(total);
    if (peek().is('{')) {
        std::size_t index = 0;
        parse_array_init(*a, 0, index, kw);
    }
    return a;
}

void Parser::parse_array_init(ArrayVal& a, std::size_t dim, std::size_t& index, const Token& where) {
    const Token open = expect('{', "to start an array initialiser");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    for (int i = 0; i < a.dims[dim]; ++i) {
        if (dim + 1 < a.dims.size()) {
            parse_array_init(a, dim + 1, index, where);
        } else {
            auto v = std::make_shared<Value>();
            InVector iv(false);
            v->data = parse_rvalue();
            a.items[index++] = v;
        }
        // commas between elements are optional, as in POV-Ray
        if (peek().is('}') && i + 1 < a.dims[dim]) error(peek(), "too few elements in the array initialiser");
        accept(',');
    }
    const Token close = next();
    if (!close.is('}')) error(close, "too many elements in the array initialiser (expected '}')");
}

}  // namespace pov::parse
