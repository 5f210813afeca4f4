// Pattern keywords and what follows them, pattern modifiers and warps, and the loop step every
// pigment, normal and texture body shares. POV-Ray 3.7 parser/parstxtr.cpp (Parse_Pattern,
// Parse_Warp). The bodies built on patterns: pigments.cpp, normals.cpp, texture_bodies.cpp;
// the maps: blend_maps.cpp.
#include <cmath>

#include <filesystem>
#include <optional>

#include "parser/pattern_bodies.hpp"
#include "tracer/texture/density_file.hpp"

namespace pov::parse {

bool is_unsupported_pattern_keyword(Kw k) {
    switch (k) {
        case Kw::k_pavement:
            return true;
        default: return false;
    }
}

// The tokens of an entry being skipped: nested blocks and brackets up to (not including) the
// `]` that closes it.
void Parser::skip_to_entry_end() {
    int depth = 0;
    for (;;) {
        const Token& p = peek();
        if (p.kind == TokKind::End) error(p, "unexpected end of file: missing ']'");
        if (depth == 0 && p.is(']')) return;
        Token t = next();
        if (t.is('{') || t.is('[')) ++depth;
        if (t.is('}') || t.is(']')) --depth;
    }
}

// The next token of a pigment, normal or texture body; false where the body ends: at its
// `}` (consumed), or for a map entry (`entry`) before the `]` that closes it.
bool Parser::next_body_token(Token& t, bool entry) {
    if (entry && peek().is(']')) return false;
    t = next();
    if (t.is('}')) {
        if (entry) error(t, "expected ']' to close the map entry");
        return false;
    }
    if (t.kind == TokKind::End) error(t, "unexpected end of file: missing '}'");
    return true;
}

// The rest of a body povtrace cannot draw: up to the entry's `]` or through the block's `}`.
void Parser::skip_body(bool entry) {
    if (entry) skip_to_entry_end();
    else skip_rest_of_block(1);
}

// Sets the pattern type and the parameters written right after its keyword (gradient's
// vector, spiral arms). False if `t` is no pattern keyword povtrace knows.
bool Parser::parse_pattern_keyword(const Token& t, Pattern& pat) {
    if (t.kind != TokKind::Keyword) return false;
    const PatternType type = pattern_from_name(t.text);
    if (type == PatternType::Count) return false;
    const PatternInfo& info = pattern_info(type);
    pat.type = type;
    pat.wave = info.wave;
    if (info.flags & kNoFreq) pat.frequency = 0.0;
    switch (type) {
        case PatternType::function: {
            const auto f = parse_function(t);
            if (!f->unsupported.empty()) unsupported(t, f->unsupported, " (in a function pattern)");
            if (f->fn->components() != 1 || f->fn->arity() != 3)
                error(t, "a function pattern needs a float function of x, y, z");
            pat.function = f->fn;
            break;
        }
        case PatternType::gradient: {
            const Vec3 v = parse_vector3();
            const double len = glm::length(v);
            pat.gradient = len > 0.0 ? v / len : v;
            break;
        }
        case PatternType::spiral1: case PatternType::spiral2:
            pat.arms = int(std::trunc(parse_float()));
            break;
        case PatternType::agate:
            pat.has_turbulence = true;  // agate always reads the turbulence parameters
            pat.agate_turb = 1.0;
            break;
        case PatternType::brick:
            pat.brick_size = Vec3(8.0, 3.0, 4.5);
            pat.mortar = 0.5;
            break;
        case PatternType::crackle:
            pat.crackle_form = Vec3(-1.0, 1.0, 0.0);
            pat.crackle_metric = 2.0;
            pat.crackle_offset = 0.0;
            pat.crackle_solid = false;
            break;
        case PatternType::quilted: pat.control0 = pat.control1 = 1.0; break;
        case PatternType::facets: pat.facets_size = 0.1; pat.facets_coords = 0.0; pat.facets_metric = 2.0; break;
        case PatternType::image_map: case PatternType::image_pattern: case PatternType::bump_map:
            parse_image_block(t, pat);  // parser/images.cpp
            break;
        case PatternType::mandel:
            pat.fractal = FractalParams{};
            pat.fractal.iterations = int(std::trunc(parse_float()));
            break;
        case PatternType::julia:
            pat.fractal = FractalParams{};
            pat.fractal.c = parse_vector2();
            optional_comma();
            pat.fractal.iterations = int(std::trunc(parse_float()));
            break;
        case PatternType::magnet: {
            pat.fractal = FractalParams{};
            const Token at = peek();
            const int kind = int(std::trunc(parse_float()));
            const Token form = next();
            if (form.is(Kw::k_mandel)) {
                if (kind != 1 && kind != 2) error(at, "invalid magnet-mandel pattern type: valid types are 1 and 2");
            } else if (form.is(Kw::k_julia)) {
                if (kind != 1 && kind != 2) error(at, "invalid magnet-julia pattern type: valid types are 1 and 2");
                pat.fractal.julia = true;
                pat.fractal.c = parse_vector2();
                optional_comma();
            } else {
                error(form, "invalid magnet pattern: expected 'mandel' or 'julia'");
            }
            pat.fractal.magnet = kind;
            pat.fractal.iterations = int(std::trunc(parse_float()));
            break;
        }
        case PatternType::pigment_pattern: {
            const Token open = expect('{', "after pigment_pattern");
            BarrierScope blocks(*this, false);
            DepthGuard guard(*this, open);
            Pigment inner = *default_layer().pigment;
            inner.where = loc_of(open);
            parse_pigment_body(inner, false);
            pat.pigment = std::make_shared<Pigment>(std::move(inner));
            break;
        }
        case PatternType::slope: parse_slope(pat.slope); break;
        case PatternType::tiling: {  // POV-Ray stores the number as an unsigned char
            const Token at = peek();
            const double v = parse_float();
            const int n = (v >= 0.0 && v < 256.0) ? int(v) : -1;
            if (n < 1 || n > 27) error(at, "Tiling number must be between 1 and 27.");
            pat.tiling = n;
            break;
        }
        case PatternType::object: parse_object_pattern(t, pat); break;
        case PatternType::density_file: parse_density_file(pat); break;
        default: break;
    }
    return true;
}

// density_file df3 "name": the file found as #include finds it (then with ".df3"), read
// once per scene; a short file or one whose size fits no voxel width is an error here.
void Parser::parse_density_file(Pattern& pat) {
    const Token kw = next();
    if (!kw.is(Kw::k_df3)) error(kw, "expected df3 after density_file");
    const Token name_tok = peek();
    const std::string name = parse_string();
    const SourceFile* from = sources_.empty() ? nullptr : sources_.back().file;
    std::string path = find_include(name, from, false);
    if (path.empty() && std::filesystem::path(name).extension().empty()) path = find_include(name + ".df3", from, false);
    if (path.empty()) error(name_tok, "cannot find density file \"" + name + "\"");
    auto it = density_files_.find(path);
    if (it == density_files_.end()) {
        std::string err;
        std::optional<tex::DensityFile> d = tex::read_df3(path, err);
        if (!d) error(name_tok, err);
        it = density_files_.emplace(path, std::make_shared<const tex::DensityFile>(std::move(*d))).first;
    }
    pat.density = it->second;
    pat.interpolate = 0;
}

// slope <v> | slope { [point_at] <v> [, lo, hi] [altitude <a> [, lo, hi]] } (POV-Ray 3.7
// parstxtr.cpp, Parse_Pattern): the vectors normalised, their lengths made weights summing to 1.
void Parser::parse_slope(SlopeParams& s) {
    s = SlopeParams{};
    s.slope = Vec3(0.0);
    auto range = [&](Vec2& mod, const char* what) {
        optional_comma();
        mod.x = optional_float(0.0);
        optional_comma();
        mod.y = optional_float(0.0);
        if (mod.y != 0.0 && mod.y == mod.x) {
            warning(peek(), std::string("zero ") + what + " range, ignored");
            mod = Vec2(0.0);
        } else {
            mod.y -= mod.x;
        }
    };
    const Token first = peek();
    if (first.is('{')) {
        next();
        BarrierScope blocks(*this, false);
        DepthGuard guard(*this, first);
        if (accept(Kw::k_point_at)) s.point_at = true;
        s.slope = parse_vector3();
        range(s.slope_mod, "slope");
        if (peek().is(Kw::k_altitude)) {
            const Token a = next();
            if (s.point_at) error(a, "'altitude' cannot be used with 'point_at' in a slope pattern");
            s.altitude = parse_vector3();
            range(s.altit_mod, "altitude");
        }
        expect('}', "to close the slope block");
    } else {
        s.slope = parse_vector3();
    }
    if (s.point_at) {
        s.slope_len = 1.0;
        s.altit_len = 0.0;
        return;
    }
    s.slope_len = glm::length(s.slope);
    s.altit_len = glm::length(s.altitude);
    if (s.slope_len != 0.0) s.slope /= s.slope_len;
    if (s.altit_len != 0.0) s.altitude /= s.altit_len;
    const double total = s.slope_len + s.altit_len;
    if (total == 0.0) error(first, "zero length for both slope and altitude");
    s.slope_len /= total;
    s.altit_len = 1.0 - s.slope_len;
}

Warp Parser::parse_warp_block(const Token& kw) {
    const Token open = expect('{', "after warp");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Warp w;
    Token t = next();
    auto orientation_and_exp = [&](bool major) {
        w.vector = Vec3(0.0, 0.0, 1.0);
        for (;;) {
            const Token& p = peek();
            if (p.is(Kw::k_orientation)) {
                next();
                const Vec3 o = parse_vector3();
                const double len = glm::length(o);
                w.vector = len > 0.0 ? o / len : o;
            } else if (p.is(Kw::k_dist_exp)) {
                next();
                w.dist_exp = parse_float();
            } else if (major && p.is(Kw::k_major_radius)) {
                next();
                w.major_radius = parse_float();
            } else {
                break;
            }
        }
    };
    switch (t.kind == TokKind::Keyword ? t.kw : Kw::k_end) {
        case Kw::k_turbulence:
            w.kind = Warp::Kind::Turbulence;
            w.turb.amount = parse_vector3();
            for (;;) {
                if (accept(Kw::k_octaves)) w.turb.octaves = std::clamp(int(std::trunc(parse_float())), 1, 10);
                else if (accept(Kw::k_omega)) w.turb.omega = parse_float();
                else if (accept(Kw::k_lambda)) w.turb.lambda = parse_float();
                else break;
            }
            break;
        case Kw::k_repeat: {
            w.kind = Warp::Kind::Repeat;
            const Vec3 v = parse_vector3();
            int axes = (v.x != 0.0) + (v.y != 0.0) + (v.z != 0.0);
            if (axes == 0) error(t, "no axis specified in repeat");
            if (axes > 1) error(t, "can only repeat along 1 axis");
            w.vector = v;
            w.flip = Vec3(1.0);
            for (;;) {
                if (accept(Kw::k_offset)) {
                    w.offset = parse_vector3();
                } else if (accept(Kw::k_flip)) {
                    const Vec3 f = parse_vector3();
                    for (int i = 0; i < 3; ++i) w.flip[i] = f[i] != 0.0 ? -1.0 : 1.0;
                } else {
                    break;
                }
            }
            break;
        }
        case Kw::k_black_hole:
            w.kind = Warp::Kind::BlackHole;
            w.vector = parse_vector3();
            optional_comma();
            w.radius = parse_float();
            for (;;) {
                if (accept(Kw::k_strength)) w.strength = parse_float();
                else if (accept(Kw::k_falloff)) w.falloff = parse_float();
                else if (accept(Kw::k_inverse)) w.inverse = true;
                else if (accept(Kw::k_repeat)) w.offset = parse_vector3();
                else if (accept(Kw::k_turbulence)) w.turb.amount = parse_vector3();
                else if (peek().is(Kw::k_type)) error(peek(), "black_hole type is not supported yet");
                else break;
            }
            break;
        case Kw::k_cylindrical: w.kind = Warp::Kind::Cylindrical; orientation_and_exp(false); break;
        case Kw::k_spherical: w.kind = Warp::Kind::Spherical; orientation_and_exp(false); break;
        case Kw::k_toroidal: w.kind = Warp::Kind::Toroidal; orientation_and_exp(true); break;
        case Kw::k_planar: {
            w.kind = Warp::Kind::Planar;
            w.vector = Vec3(0.0, 0.0, 1.0);
            if (starts_expression(peek())) {
                const Vec3 o = parse_vector3();
                const double len = glm::length(o);
                w.vector = len > 0.0 ? o / len : o;
                optional_comma();
                w.plane_offset = parse_float();
            }
            break;
        }
        case Kw::k_cubic: error(t, "warp cubic is not supported yet");
        default: error(t, "expected a warp type (turbulence, repeat, black_hole, cylindrical, spherical, toroidal, planar)");
    }
    expect('}', "to close the warp");
    (void)kw;
    return w;
}

// A pattern modifier for any pattern use. False if `t` is none.
bool Parser::parse_pattern_modifier(const Token& t, Pattern& pat) {
    Transform tr;
    if (parse_transform_item(t, tr)) {
        pat.add_transform(tr);
        return true;
    }
    if (t.kind != TokKind::Keyword) return false;
    auto only = [&](PatternType want, const char* what) {
        if (pat.type != want) error(t, t.text + " can only be used with " + what);
    };
    switch (t.kw) {
        case Kw::k_turbulence: pat.has_turbulence = true; pat.turbulence.amount = parse_vector3(); return true;
        case Kw::k_octaves:
            pat.has_turbulence = true;
            pat.turbulence.octaves = std::clamp(int(std::trunc(parse_float())), 1, 10);
            return true;
        case Kw::k_omega: pat.has_turbulence = true; pat.turbulence.omega = parse_float(); return true;
        case Kw::k_lambda: pat.has_turbulence = true; pat.turbulence.lambda = parse_float(); return true;
        case Kw::k_frequency: pat.frequency = parse_float(); return true;
        case Kw::k_phase: pat.phase = parse_float(); return true;
        case Kw::k_ramp_wave: pat.wave = WaveType::Ramp; return true;
        case Kw::k_triangle_wave: pat.wave = WaveType::Triangle; return true;
        case Kw::k_sine_wave: pat.wave = WaveType::Sine; return true;
        case Kw::k_scallop_wave: pat.wave = WaveType::Scallop; return true;
        case Kw::k_cubic_wave: pat.wave = WaveType::Cubic; return true;
        case Kw::k_poly_wave:
            pat.wave = WaveType::Poly;
            pat.exponent = optional_float(pat.exponent);
            return true;
        case Kw::k_noise_generator: {
            const int g = parse_int("noise_generator", 0, 3);
            pat.noise_generator = g;
            return true;
        }
        case Kw::k_agate_turb:
            only(PatternType::agate, "agate");
            pat.agate_turb = parse_float();
            pat.has_turbulence = true;
            return true;
        case Kw::k_brick_size: only(PatternType::brick, "brick"); pat.brick_size = parse_vector3(); return true;
        case Kw::k_mortar: only(PatternType::brick, "brick"); pat.mortar = parse_float(); return true;
        case Kw::k_form: only(PatternType::crackle, "crackle"); pat.crackle_form = parse_vector3(); return true;
        case Kw::k_offset: only(PatternType::crackle, "crackle"); pat.crackle_offset = parse_float(); return true;
        case Kw::k_solid: only(PatternType::crackle, "crackle"); pat.crackle_solid = true; return true;
        case Kw::k_metric:
            if (pat.type == PatternType::facets) pat.facets_metric = parse_vector3().x;
            else { only(PatternType::crackle, "crackle or facets"); pat.crackle_metric = parse_vector3().x; }
            return true;
        case Kw::k_control0: only(PatternType::quilted, "quilted"); pat.control0 = parse_float(); return true;
        case Kw::k_control1: only(PatternType::quilted, "quilted"); pat.control1 = parse_float(); return true;
        case Kw::k_coords: only(PatternType::facets, "facets"); pat.facets_coords = parse_float(); return true;
        case Kw::k_exterior: case Kw::k_interior: {
            if (pat.type != PatternType::mandel && pat.type != PatternType::julia && pat.type != PatternType::magnet)
                error(t, t.text + " can only be used with mandel, julia or magnet");
            const Token at = peek();
            const int type = int(std::trunc(parse_float()));
            optional_comma();
            const double factor = parse_float();
            if (t.is(Kw::k_exterior)) {
                if (type < 0 || type > 8) error(at, "invalid fractal pattern exterior type: valid types are 0 to 8");
                pat.fractal.exterior = type;
                pat.fractal.efactor = factor;
            } else {
                if (type < 0 || type > 6) error(at, "invalid fractal pattern interior type: valid types are 0 to 6");
                pat.fractal.interior = type;
                pat.fractal.ifactor = factor;
            }
            return true;
        }
        case Kw::k_interpolate:
            if (pat.type != PatternType::density_file) error(t, "interpolate can only be used with density_file here");
            pat.interpolate = int(std::trunc(parse_float()));
            return true;
        case Kw::k_exponent: {
            if (pat.type != PatternType::mandel && pat.type != PatternType::julia)
                error(t, "exponent can only be used with mandel or julia");
            const int e = int(std::trunc(parse_float()));
            if (e >= 2 && e <= 33) {
                pat.fractal.exponent = e;
            } else {
                warning(t, "invalid fractal pattern exponent (supported: 2 to 33), using 2");
                pat.fractal.exponent = 2;
            }
            return true;
        }
        case Kw::k_size: only(PatternType::facets, "facets"); pat.facets_size = parse_float(); return true;
        case Kw::k_warp: {
            Warp w = parse_warp_block(t);
            pat.warps.insert(pat.warps.begin(), w);  // a warp becomes the head of the list
            return true;
        }
        default: return false;
    }
}

}  // namespace pov::parse
