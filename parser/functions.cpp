// Built-in functions: maths, vectors, strings, arrays, random numbers.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "parser/parser.hpp"
#include "parser/trace.hpp"
#include "tracer/texture/noise.hpp"

namespace pov::parse {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string format_float(double f, int width, int precision) {
    if (precision < 0) precision = 6;
    if (precision > 40) precision = 40;
    char buf[512];
    if (width < 0)
        std::snprintf(buf, sizeof buf, "%0*.*f", std::min(-width, 200), precision, f);
    else
        std::snprintf(buf, sizeof buf, "%*.*f", std::min(width, 200), precision, f);
    return buf;
}

VecVal vec3(const Vec3& v) {
    VecVal r;
    r.c = {v.x, v.y, v.z, 0, 0};
    return r;
}
Vec3 as3(const VecVal& v) { return Vec3(v.c[0], v.c[1], v.n == 2 ? 0.0 : v.c[2]); }

// The box of an object-space box under `t` (all eight corners), merged into lo/hi.
void extend_box(const Vec3& a, const Vec3& b, const Transform& t, Vec3& lo, Vec3& hi) {
    for (int i = 0; i < 8; ++i) {
        const Vec3 p = t.point(Vec3(i & 1 ? b.x : a.x, i & 2 ? b.y : a.y, i & 4 ? b.z : a.z));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
}

// min_extent / max_extent: POV-Ray's bounding box of the object (its shapes' boxes carried
// through their transforms; text: each glyph's font box, z from -1e-6 to depth + 1e-6 as
// POV-Ray's TrueType::Compute_BBox). False (with the shape named) where not known yet.
bool object_extent(const Object& o, const Transform& parent, Vec3& lo, Vec3& hi, std::string& what) {
    const Transform t = o.transform.then(parent);
    lo = Vec3(std::numeric_limits<double>::infinity());
    hi = -lo;
    if (const auto* s = std::get_if<Sphere>(&o.geometry)) {
        extend_box(s->center - Vec3(s->radius), s->center + Vec3(s->radius), t, lo, hi);
        return true;
    }
    if (const auto* b = std::get_if<Box>(&o.geometry)) {
        extend_box(glm::min(b->corner1, b->corner2), glm::max(b->corner1, b->corner2), t, lo, hi);
        return true;
    }
    if (const auto* c = std::get_if<Cylinder>(&o.geometry)) {
        const Vec3 r(std::abs(c->radius));
        extend_box(glm::min(c->base, c->cap) - r, glm::max(c->base, c->cap) + r, t, lo, hi);
        return true;
    }
    if (const auto* c = std::get_if<Cone>(&o.geometry)) {
        const Vec3 r(std::max(std::abs(c->base_radius), std::abs(c->cap_radius)));
        extend_box(glm::min(c->base, c->cap) - r, glm::max(c->base, c->cap) + r, t, lo, hi);
        return true;
    }
    if (const auto* tor = std::get_if<Torus>(&o.geometry)) {
        const double e = tor->major + tor->minor;
        extend_box(Vec3(-e, -tor->minor, -e), Vec3(e, tor->minor, e), t, lo, hi);
        return true;
    }
    if (const auto* g = std::get_if<Glyph>(&o.geometry)) {
        const double u = g->outline->units_per_em;
        extend_box(Vec3(g->outline->xmin / u, g->outline->ymin / u, -1e-6),
                   Vec3(g->outline->xmax / u, g->outline->ymax / u, g->depth + 1e-6), t, lo, hi);
        return true;
    }
    if (const auto* b = std::get_if<Blob>(&o.geometry)) {
        // POV-Ray's box of a blob (blob.cpp, Compute_BBox): the bounding spheres of the
        // components of positive strength (a cylinder's: about its middle, radius^2 = r^2 +
        // (length/2)^2), each carried through the component's transforms
        Vec3 blo(std::numeric_limits<double>::infinity()), bhi(-std::numeric_limits<double>::infinity());
        for (const BlobComponent& c : b->components) {
            if (!(c.strength > 0.0)) continue;
            Vec3 centre = c.a;
            double r = std::abs(c.radius);
            if (c.cylinder) {
                centre = 0.5 * (c.a + c.b);
                r = std::sqrt(c.radius * c.radius + 0.25 * glm::dot(c.b - c.a, c.b - c.a));
            }
            extend_box(centre - Vec3(r), centre + Vec3(r), c.transform, blo, bhi);
        }
        if (!(blo.x <= bhi.x)) {
            what = "a blob without a component of positive strength";
            return false;
        }
        extend_box(blo, bhi, t, lo, hi);
        return true;
    }
    if (const auto* s = std::get_if<SphereSweep>(&o.geometry)) {
        // POV-Ray's box of a sphere_sweep (sphsweep.cpp, Compute_BBox): the modeling spheres,
        // with twice their radius for a cubic_spline sweep
        const double k = s->spline == SweepSpline::CatmullRom ? 2.0 : 1.0;
        Vec3 blo(std::numeric_limits<double>::infinity()), bhi(-std::numeric_limits<double>::infinity());
        for (std::size_t i = 0; i < s->centers.size() && i < s->radii.size(); ++i) {
            blo = glm::min(blo, s->centers[i] - Vec3(k * s->radii[i]));
            bhi = glm::max(bhi, s->centers[i] + Vec3(k * s->radii[i]));
        }
        extend_box(blo, bhi, t, lo, hi);
        return true;
    }
    if (const auto* ov = std::get_if<Ovus>(&o.geometry)) {
        // POV-Ray's box of an ovus (ovus.cpp, Compute_BBox): the widest of the two spheres and
        // the joining lemon, from the bottom pole to the top sphere's top
        const double b = ov->bottom, tp = ov->top;
        double rc, v, h;
        if (b > tp) {
            rc = 2.0 * b;
            v = 2.0 * tp - b - tp * tp / (2.0 * b);
            h = std::sqrt(std::max(0.0, b * b - v * v));
        } else {
            rc = 2.0 * tp;
            v = -2.0 * tp + b + 1.5 * tp * tp / b;
            h = std::sqrt(std::max(0.0, tp * tp - (v - b) * (v - b)));
        }
        const double w = std::max({rc - h, b, tp});
        extend_box(Vec3(-w, -b, -w), Vec3(w, b + tp, w), t, lo, hi);
        return true;
    }
    if (std::holds_alternative<Superellipsoid>(o.geometry)) {
        extend_box(Vec3(-1.0001), Vec3(1.0001), t, lo, hi);  // super.cpp, Compute_BBox
        return true;
    }
    if (const auto* c = std::get_if<Csg>(&o.geometry)) {
        bool first = true;
        for (const Object& ch : c->children) {
            Vec3 a, b;
            if (!object_extent(ch, t, a, b, what)) return false;
            if (c->op == CsgOp::Intersection && !first) {
                lo = glm::max(lo, a);
                hi = glm::min(hi, b);
            } else {
                lo = glm::min(lo, a);
                hi = glm::max(hi, b);
            }
            first = false;
            if (c->op == CsgOp::Difference) break;  // the first operand bounds a difference
        }
        return !first;
    }
    what = "this shape";
    return false;
}
}  // namespace

double Parser::checked(double r, const Token& where, const char* fname) const {
    if (std::isnan(r)) error(where, std::string("domain error in ") + fname + "()");
    return r;
}

Val Parser::parse_builtin(const Token& kw) {
    if (kw.kw == Kw::k_defined) {
        expect('(', "after defined");
        Token id = raw_next();
        bool def = id.kind == TokKind::Keyword;
        if (id.kind == TokKind::Ident) def = lookup(id.text) != nullptr;
        else if (!def) error(id, "expected an identifier in defined()");
        expect(')', "closing defined(");
        return def ? 1.0 : 0.0;
    }
    switch (kw.kw) {
        case Kw::k_min_extent: case Kw::k_max_extent: {
            expect('(', ("after " + kw.text).c_str());
            const Token id = next();
            if (id.kind != TokKind::Ident || !id.sym || !std::holds_alternative<std::shared_ptr<const ObjectVal>>(id.sym->data))
                error(id, "expected an object identifier in " + kw.text + "()");
            expect(')', ("closing " + kw.text + "(").c_str());
            const auto& ov = *std::get<std::shared_ptr<const ObjectVal>>(id.sym->data);
            if (!ov.unsupported.empty()) error(id, kw.text + " of " + ov.unsupported.front().feature + " is not supported yet");
            Vec3 lo, hi;
            std::string what;
            if (!object_extent(ov.obj, Transform{}, lo, hi, what))
                error(id, kw.text + " of " + what + " is not supported yet");
            return vec3(kw.kw == Kw::k_min_extent ? lo : hi);
        }
        case Kw::k_trace: return parse_trace_call(*this, kw);
        case Kw::k_spline: return parse_spline_block(kw);
        case Kw::k_inside: return parse_inside_call(*this, kw);
        case Kw::k_vturbulence: {
            // vturbulence(lambda, omega, octaves, point): POV-Ray's DTurbulence, octaves
            // truncated and held to 1..10 as its parser does
            expect('(', "after vturbulence");
            tex::Turbulence turb;
            {
                RelationsScope rel(*this, true);
                turb.lambda = parse_float();
                optional_comma();
                turb.omega = parse_float();
                optional_comma();
                const double oct = parse_float();
                turb.octaves = std::isnan(oct) || oct < 1 ? 1 : oct > 10 ? 10 : int(oct);
                optional_comma();
                const Vec3 p = parse_vector3();
                optional_comma();
                expect(')', "closing vturbulence(");
                return vec3(tex::dturbulence(p, turb));
            }
        }
        case Kw::k_internal: case Kw::k_bitwise_and: case Kw::k_bitwise_or: case Kw::k_bitwise_xor: {
            unsupported(kw, kw.text);
            // check mode: skip the arguments; the value is 0
            skip_parenthesised(kw);
            return 0.0;
        }
        default: break;
    }
    // every other built-in takes a parenthesised argument list
    const Token& open = peek();
    if (!open.is('(')) {
        if (kw.kind == TokKind::Keyword)
            error(kw, "'" + kw.text + "' cannot be used in an expression here (or is not supported yet)");
        error(kw, "expected '(' after " + kw.text);
    }
    next();
    std::vector<Val> args;
    std::vector<Token> at;
    if (!accept(')')) {
        RelationsScope rel(*this, true);  // a parenthesised list: comparisons allowed
        for (;;) {
            at.push_back(peek());
            args.push_back(parse_expression());
            const Token sep = next();
            if (sep.is(')')) break;
            if (!sep.is(',')) error(sep, "expected ',' or ')' in the arguments of " + kw.text);
        }
    }
    auto need = [&](std::size_t lo, std::size_t hi) {
        if (args.size() < lo || args.size() > hi)
            error(kw, kw.text + "() takes " +
                          (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)) +
                          " arguments, " + std::to_string(args.size()) + " given");
    };
    auto f = [&](std::size_t i) { return to_float(args[i], at[i]); };
    auto vec = [&](std::size_t i) { return to_vec(args[i], at[i]); };
    auto str = [&](std::size_t i) { return to_string(args[i], at[i]); };
    const char* name = kw.text.c_str();

    switch (kw.kw) {
        case Kw::k_abs: need(1, 1); return std::abs(f(0));
        case Kw::k_acos: need(1, 1); if (std::abs(f(0)) > 1) error(kw, "acos() argument outside [-1, 1]"); return std::acos(f(0));
        case Kw::k_asin: need(1, 1); if (std::abs(f(0)) > 1) error(kw, "asin() argument outside [-1, 1]"); return std::asin(f(0));
        case Kw::k_atan: need(1, 1); return std::atan(f(0));
        case Kw::k_atan2: need(2, 2); return std::atan2(f(0), f(1));
        case Kw::k_ceil: need(1, 1); return std::ceil(f(0));
        case Kw::k_floor: need(1, 1); return std::floor(f(0));
        case Kw::k_int: need(1, 1); return std::trunc(f(0));
        case Kw::k_cos: need(1, 1); return std::cos(f(0));
        case Kw::k_sin: need(1, 1); return std::sin(f(0));
        case Kw::k_tan: need(1, 1); return std::tan(f(0));
        case Kw::k_cosh: need(1, 1); return std::cosh(f(0));
        case Kw::k_sinh: need(1, 1); return std::sinh(f(0));
        case Kw::k_tanh: need(1, 1); return std::tanh(f(0));
        case Kw::k_acosh: need(1, 1); if (f(0) < 1) error(kw, "acosh() argument below 1"); return std::acosh(f(0));
        case Kw::k_asinh: need(1, 1); return std::asinh(f(0));
        case Kw::k_atanh: need(1, 1); if (std::abs(f(0)) >= 1) error(kw, "atanh() argument outside (-1, 1)"); return std::atanh(f(0));
        case Kw::k_degrees: need(1, 1); return f(0) * 180.0 / kPi;
        case Kw::k_radians: need(1, 1); return f(0) * kPi / 180.0;
        case Kw::k_exp: need(1, 1); return std::exp(f(0));
        case Kw::k_ln: need(1, 1); if (f(0) <= 0) error(kw, "ln() of a number <= 0"); return std::log(f(0));
        case Kw::k_log: need(1, 1); if (f(0) <= 0) error(kw, "log() of a number <= 0"); return std::log10(f(0));
        case Kw::k_sqrt: need(1, 1); if (f(0) < 0) error(kw, "sqrt() of a negative number"); return std::sqrt(f(0));
        case Kw::k_pow: need(2, 2); return checked(std::pow(f(0), f(1)), kw, name);
        case Kw::k_div: {
            need(2, 2);
            if (f(1) == 0) { warning(kw, "division by zero"); return HUGE_VAL; }
            return std::trunc(f(0) / f(1));
        }
        case Kw::k_mod: {
            need(2, 2);
            if (f(1) == 0) { warning(kw, "division by zero in mod()"); return HUGE_VAL; }
            return std::fmod(f(0), f(1));
        }
        case Kw::k_max: case Kw::k_min: {
            if (args.empty()) need(1, 1000);
            double r = f(0);
            for (std::size_t i = 1; i < args.size(); ++i) r = kw.kw == Kw::k_max ? std::max(r, f(i)) : std::min(r, f(i));
            return r;
        }
        case Kw::k_select: {
            need(3, 4);
            const double s = f(0);
            if (args.size() == 3) return s < 0 ? args[1] : args[2];
            return s < 0 ? args[1] : s == 0 ? args[2] : args[3];
        }
        case Kw::k_vlength: need(1, 1); return glm::length(as3(vec(0)));
        case Kw::k_vnormalize: {
            need(1, 1);
            const Vec3 v = as3(vec(0));
            const double l = glm::length(v);
            if (l == 0) error(kw, "vnormalize() of a zero vector");
            return vec3(v / l);
        }
        case Kw::k_vdot: need(2, 2); return glm::dot(as3(vec(0)), as3(vec(1)));
        case Kw::k_vcross: need(2, 2); return vec3(glm::cross(as3(vec(0)), as3(vec(1))));
        case Kw::k_vrotate: need(2, 2); return vec3(Transform::rotate(as3(vec(1))).point(as3(vec(0))));
        case Kw::k_vaxis_rotate: {
            need(3, 3);
            const Vec3 axis = as3(vec(1));
            if (glm::length(axis) == 0) error(kw, "vaxis_rotate() about a zero axis");
            return vec3(Transform::axis_rotate(axis, f(2)).vector(as3(vec(0))));
        }
        case Kw::k_seed: {
            need(1, 1);
            // whole seeds of any size wrap modulo 2^32; converting NaN, inf or beyond 2^63 is UB
            const double sd = f(0);
            if (!std::isfinite(sd)) error(at[0], "seed() of a number that is not finite");
            rand_streams_.push_back(static_cast<std::uint32_t>(static_cast<std::int64_t>(std::fmod(std::trunc(sd), 4294967296.0))));
            return static_cast<double>(rand_streams_.size() - 1);
        }
        case Kw::k_rand: {
            need(1, 1);
            const double s = f(0);
            if (!(s >= 0 && s < static_cast<double>(rand_streams_.size())))  // NaN too
                error(kw, "rand() of something that is not a seed() stream");
            // POV-Ray 3.7's generator: a 32-bit linear congruential step, scaled to [0, 1].
            std::uint32_t& st = rand_streams_[static_cast<std::size_t>(s)];
            st = st * 1812433253u + 12345u;
            return static_cast<double>(st) / 4294967295.0;
        }
        case Kw::k_strlen: need(1, 1); return static_cast<double>(str(0).size());
        case Kw::k_str:
            need(3, 3);
            return format_float(f(0), whole(f(1), at[1], "the str() length", -1000000, 1000000),
                                whole(f(2), at[2], "the str() precision", -1000000, 1000000));
        case Kw::k_vstr: {
            need(5, 5);
            const int n = whole(f(0), at[0], "the vstr() component count", -1000000, 1000000);
            const VecVal v = vec(1);
            const std::string sep = str(2);
            std::string out;
            for (int i = 0; i < std::clamp(n, 0, 5); ++i) {
                if (i) out += sep;
                out += format_float(v.c[static_cast<std::size_t>(i)],
                                    whole(f(3), at[3], "the vstr() length", -1000000, 1000000),
                                    whole(f(4), at[4], "the vstr() precision", -1000000, 1000000));
            }
            return out;
        }
        case Kw::k_concat: {
            std::string out;
            for (std::size_t i = 0; i < args.size(); ++i) out += str(i);
            return out;
        }
        case Kw::k_chr: need(1, 1); return std::string(1, static_cast<char>(whole(f(0), at[0], "the chr() code", 0, 255)));
        case Kw::k_substr: {
            need(3, 3);
            const std::string s = str(0);
            const int p = whole(f(1), at[1], "the substr() position", -2147483647, 2147483647);
            const int l = whole(f(2), at[2], "the substr() length", -2147483647, 2147483647);
            if (p < 1 || l < 0 || static_cast<std::size_t>(p - 1) + static_cast<std::size_t>(l) > s.size())
                error(kw, "substr() out of range");
            return s.substr(static_cast<std::size_t>(p - 1), static_cast<std::size_t>(l));
        }
        case Kw::k_val: need(1, 1); return std::strtod(str(0).c_str(), nullptr);
        case Kw::k_asc: need(1, 1); { const std::string s = str(0); return s.empty() ? 0.0 : static_cast<double>(static_cast<unsigned char>(s[0])); }
        case Kw::k_strupr: case Kw::k_strlwr: {
            need(1, 1);
            std::string s = str(0);
            for (char& c : s) c = static_cast<char>(kw.kw == Kw::k_strupr ? std::toupper(static_cast<unsigned char>(c)) : std::tolower(static_cast<unsigned char>(c)));
            return s;
        }
        case Kw::k_strcmp: {
            need(2, 2);
            const int c = str(0).compare(str(1));
            return static_cast<double>(c < 0 ? -1 : c > 0 ? 1 : 0);
        }
        case Kw::k_file_exists: {
            need(1, 1);
            const std::string n = str(0);
            std::error_code ec;
            if (std::filesystem::is_regular_file(n, ec)) return 1.0;
            const SourceFile* from = sources_.empty() ? nullptr : sources_.back().file;
            const std::string p = find_include(n, from);
            return !p.empty() && std::filesystem::path(p).filename() == std::filesystem::path(n).filename() ? 1.0 : 0.0;
        }
        case Kw::k_dimensions: case Kw::k_dimension_size: {
            need(kw.kw == Kw::k_dimensions ? 1 : 2, kw.kw == Kw::k_dimensions ? 1 : 2);
            const auto* a = std::get_if<std::shared_ptr<ArrayVal>>(&args[0]);
            if (!a) error(at[0], std::string(name) + "() needs an array");
            if (kw.kw == Kw::k_dimensions) return static_cast<double>((*a)->dims.size());
            const int d = whole(f(1), at[1], "the dimension", -2147483647, 2147483647);
            if (d < 1 || d > static_cast<int>((*a)->dims.size())) return 0.0;
            return static_cast<double>((*a)->dims[static_cast<std::size_t>(d - 1)]);
        }
        default: break;
    }
    error(kw, "'" + kw.text + "' is not a function");
}

}  // namespace pov::parse
