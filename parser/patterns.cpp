// Patterns and what is built on them: pigment, normal and patterned texture bodies, pattern
// modifiers, warps, and the blend maps (colour_map, pigment_map, normal_map, slope_map,
// texture_map). POV-Ray 3.7 parser/parstxtr.cpp (Parse_Pattern, Parse_Warp) and
// parser/express.cpp (Parse_Blend_Map, Parse_Blend_List, Parse_Colour_Map).
#include <cmath>
#include <cstdio>

#include <filesystem>
#include <optional>

#include "parser/parser.hpp"
#include "tracer/texture/density_file.hpp"

namespace pov::parse {

namespace {
constexpr std::size_t kMaxMapEntries = 256;  // POV-Ray's MAX_BLEND_MAP_ENTRIES

// Pattern keywords POV-Ray has that povtrace does not draw yet: parsed over, reported where used.
bool is_unsupported_pattern_keyword(Kw k) {
    switch (k) {
        case Kw::k_pavement: case Kw::k_tiling: case Kw::k_object: case Kw::k_material_map:
            return true;
        default: return false;
    }
}

// The tokens of an entry being skipped: nested blocks and brackets up to (not including) the
// `]` that closes it.
}  // namespace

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

// ---- colour maps ------------------------------------------------------------------------

namespace {
// POV-Ray takes map entries as written and searches them in that order (Search_Blend_Map);
// entries out of order are legal but almost always a mistake (woods.inc has some): warned.
void check_entry_order(Parser& p, const Token& at, double prev, double v, const char* map) {
    if (v < prev) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s entry %g after %g: entries are not in ascending order", map, v, prev);
        p.warning(at, buf);
    }
}
}  // namespace

std::shared_ptr<const ColorMap> Parser::parse_color_map_block() {
    const Token open = expect('{', "after color_map");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    ColorMap map;
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::Ident && t.sym && std::holds_alternative<std::shared_ptr<const ColorMap>>(t.sym->data)) {
            map = *std::get<std::shared_ptr<const ColorMap>>(t.sym->data);
            continue;
        }
        if (!t.is('[')) error(t, "expected '[' to start a color_map entry");
        const Token& at = peek();
        const Token vt = at;
        const double v1 = parse_float();
        optional_comma();
        const Token& p = peek();
        const bool two = p.kind == TokKind::Number || p.is('(') ||
                         (p.kind == TokKind::Ident && p.sym && std::holds_alternative<double>(p.sym->data));
        auto add = [&](double v, const RGBFT& c) {
            if (map.entries.size() >= kMaxMapEntries)
                error(t, "too many entries in color_map (at most " + std::to_string(kMaxMapEntries) + ")");
            if (!map.entries.empty()) check_entry_order(*this, vt, map.entries.back().value, v, "color_map");
            map.entries.push_back({v, c});
        };
        if (two) {
            // old two-value form: [a, b color c1 color c2]
            const double v2 = parse_float();
            optional_comma();
            const RGBFT c1 = parse_color();
            optional_comma();
            const RGBFT c2 = parse_color();
            add(v1, c1);
            add(v2, c2);
        } else {
            add(v1, parse_color());
        }
        expect(']', "to close a color_map entry");
    }
    if (map.entries.empty()) error(open, "a color_map needs at least one entry");
    return std::make_shared<ColorMap>(std::move(map));
}

// `[value item]...` of pigment_map, normal_map, texture_map and slope_map; `item` parses the
// entry's contents (up to the `]`).
template <class F>
void Parser::parse_map_entries(const Token& open, const char* name, F&& item, bool weights) {
    std::size_t n = 0;
    double prev = 0.0;
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (!t.is('[')) error(t, std::string("expected '[' to start a ") + name + " entry");
        if (n >= kMaxMapEntries)
            error(t, std::string("too many entries in ") + name + " (at most " + std::to_string(kMaxMapEntries) + ")");
        const Token vt = peek();
        no_less_than_ = true;  // `[0 <0, 1>]`: the value ends before the vector
        double v = 1.0;  // average's weights may be left out
        try {
            if (!weights || starts_expression(peek())) v = parse_float();
        } catch (...) {
            no_less_than_ = false;
            throw;
        }
        no_less_than_ = false;
        optional_comma();
        if (n > 0 && !weights) check_entry_order(*this, vt, prev, v, name);
        prev = v;
        item(v);
        ++n;
        expect(']', (std::string("to close a ") + name + " entry").c_str());
    }
    if (n == 0) error(open, std::string("a ") + name + " needs at least one entry");
}

std::shared_ptr<const BlendMapVal> Parser::parse_blend_map_value(const Token& kw) {
    const Token open = expect('{', ("after " + kw.text).c_str());
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    auto m = std::make_shared<BlendMapVal>();
    switch (kw.kw) {
        case Kw::k_pigment_map:
            m->kind = BlendMapVal::Kind::Pigment;
            parse_map_entries(open, "pigment_map", [&](double v) {
                Pigment e = *default_layer().pigment;
                e.where = loc_of(peek());
                parse_pigment_body(e, true);
                m->pigments.push_back({v, std::make_shared<Pigment>(std::move(e))});
            });
            break;
        case Kw::k_normal_map:
            m->kind = BlendMapVal::Kind::Normal;
            parse_map_entries(open, "normal_map", [&](double v) {
                NormalPerturbation e = default_layer().normal ? *default_layer().normal : NormalPerturbation{};
                parse_normal_body(e, true);
                const bool flat = e.pattern.is_plain() && e.unsupported.empty();
                m->normals.push_back({v, flat ? nullptr : std::make_shared<NormalPerturbation>(std::move(e))});
            });
            break;
        case Kw::k_texture_map:
            m->kind = BlendMapVal::Kind::Texture;
            parse_map_entries(open, "texture_map", [&](double v) {
                Texture e;
                e.layers.push_back(default_layer());
                parse_texture_body(e, true);
                m->textures.push_back({v, std::make_shared<Texture>(std::move(e))});
            });
            break;
        default:
            m->kind = BlendMapVal::Kind::Slope;
            parse_map_entries(open, "slope_map", [&](double v) { m->slopes.push_back({v, parse_vector2()}); });
            break;
    }
    return m;
}

namespace {
// `{ Identifier }` as a whole map block: the declared map of that kind, or null.
const BlendMapVal* map_identifier(Parser& p, BlendMapVal::Kind kind, const char* name) {
    const Token& id = p.peek();
    if (id.kind != TokKind::Ident || !id.sym) return nullptr;
    const auto* m = std::get_if<std::shared_ptr<const BlendMapVal>>(&id.sym->data);
    if (!m) return nullptr;
    Token t = p.next();
    if ((*m)->kind != kind) p.error(t, std::string("expected a ") + name + " identifier");
    p.expect('}', (std::string("to close the ") + name).c_str());
    return m->get();
}
}  // namespace

// ---- pigments -----------------------------------------------------------------------------

namespace {
void mark_unsupported(Pigment& p, const Token& t, const std::string& what) {
    if (!p.unsupported.empty()) return;
    p.unsupported = what;
    p.where = loc_of(t);
}
}  // namespace

std::shared_ptr<const Pigment> Parser::parse_pigment_block(const Pigment& base) {
    const Token open = expect('{', "after pigment");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Pigment p = base;
    if (p.where.line == 0) p.where = loc_of(open);
    parse_pigment_body(p, false);
    if ((pattern_info(p.pattern.type).flags & kAverage) && p.map_kind != Pigment::MapKind::Pigment)
        error(open, "average needs a pigment_map");
    return std::make_shared<Pigment>(std::move(p));
}

void Parser::parse_pigment_list(Pigment& p, int count) {
    const ColorMap defaults = default_color_map(p.pattern.type);
    p.map = ColorMap{};
    p.pigments.clear();
    if (peek().is(Kw::k_pigment)) {
        p.map_kind = Pigment::MapKind::Pigment;
        int i = 0;
        while (i < count && peek().is(Kw::k_pigment)) {
            next();
            p.pigments.push_back({double(i), parse_pigment_block(*default_layer().pigment)});
            optional_comma();
            ++i;
        }
        for (; i < count; ++i) p.pigments.push_back({double(i), default_layer().pigment});
        return;
    }
    p.map_kind = Pigment::MapKind::Color;
    int i = 0;
    while (i < count && starts_color(peek()) && !(peek().kind == TokKind::Ident && peek().sym &&
                                                  !std::holds_alternative<VecVal>(peek().sym->data) &&
                                                  !std::holds_alternative<double>(peek().sym->data))) {
        p.map.entries.push_back({double(i), parse_color()});
        optional_comma();
        ++i;
    }
    for (; i < count; ++i) p.map.entries.push_back({double(i), defaults.entries[std::size_t(i)].color});
}

void Parser::parse_pigment_body(Pigment& p, bool entry) {
    for (;;) {
        if (entry && peek().is(']')) return;
        Token t = next();
        if (t.is('}')) {
            if (entry) error(t, "expected ']' to close the map entry");
            return;
        }
        if (t.kind == TokKind::End) error(t, "unexpected end of file: missing '}'");
        if (t.kind == TokKind::Ident && t.sym) {
            if (auto* pp = std::get_if<std::shared_ptr<const Pigment>>(&t.sym->data)) {
                const bool uv = p.uv_mapping;  // `uv_mapping P`: P is what is uv-mapped
                p = **pp;
                p.uv_mapping = p.uv_mapping || uv;
                continue;
            }
        }
        const bool pattern_kw = t.kind == TokKind::Keyword && pattern_from_name(t.text) != PatternType::Count;
        if (t.kind == TokKind::Ident || t.kind == TokKind::Number || t.is('<') || t.is('(') ||
            (t.kind == TokKind::Keyword && starts_color(t) && !pattern_kw && !is_unsupported_pattern_keyword(t.kw))) {
            unget(t);
            p.color = parse_color();
            p.pattern = Pattern{};
            p.map_kind = Pigment::MapKind::Default;
            continue;
        }
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in pigment");
        if (is_unsupported_pattern_keyword(t.kw)) {
            mark_unsupported(p, t, t.text);
            if (entry) skip_to_entry_end();
            else skip_rest_of_block(1);
            return;
        }
        if (pattern_kw) {
            const Pattern keep = p.pattern;
            p.pattern.type = PatternType::Plain;
            parse_pattern_keyword(t, p.pattern);
            // transforms and warps written before the pattern keyword stay
            p.pattern.warps = keep.warps;
            if (pattern_info(p.pattern.type).flags & kNormalOnly) error(t, t.text + " can only be used in a normal");
            if (pattern_info(p.pattern.type).flags & kTodo) mark_unsupported(p, t, t.text);
            if (const int n = pattern_info(p.pattern.type).list_items()) parse_pigment_list(p, n);
            else if (p.map_kind == Pigment::MapKind::Color && p.map.entries.empty()) p.map_kind = Pigment::MapKind::Default;
            continue;
        }
        if (parse_pattern_modifier(t, p.pattern)) continue;
        switch (t.kw) {
            case Kw::k_uv_mapping:  // the rest of the block is the uv-mapped pigment
                p.uv_mapping = true;
                p.pattern.warps.clear();
                continue;
            case Kw::k_color_map: case Kw::k_colour_map:
                if (pattern_info(p.pattern.type).list_items() || (pattern_info(p.pattern.type).flags & kAverage))
                    error(t, "cannot use color_map with this pattern type");
                p.map = *parse_color_map_block();
                p.map_kind = Pigment::MapKind::Color;
                continue;
            case Kw::k_density_map:
                if (!density_mode_) error(t, "density_map can only be used in a density");
                [[fallthrough]];
            case Kw::k_pigment_map: {
                if (density_mode_ && t.is(Kw::k_pigment_map)) error(t, "pigment_map can only be used in a pigment");
                if (pattern_info(p.pattern.type).list_items()) error(t, "cannot use " + t.text + " with this pattern type");
                const Token open = expect('{', "after pigment_map");
                BarrierScope blocks(*this, false);
                DepthGuard guard(*this, open);
                p.pigments.clear();
                if (const BlendMapVal* m = map_identifier(*this, BlendMapVal::Kind::Pigment, "pigment_map")) {
                    p.pigments = m->pigments;
                } else {
                    parse_map_entries(open, "pigment_map", [&](double v) {
                        Pigment e = *default_layer().pigment;
                        e.where = loc_of(peek());
                        parse_pigment_body(e, true);
                        p.pigments.push_back({v, std::make_shared<Pigment>(std::move(e))});
                    }, (pattern_info(p.pattern.type).flags & kAverage) != 0);
                }
                p.map_kind = Pigment::MapKind::Pigment;
                continue;
            }
            case Kw::k_quick_color: case Kw::k_quick_colour:
                parse_color();  // POV-Ray uses it only for +Q5 and below
                continue;
            default: break;
        }
        error(t, "unexpected '" + t.text + "' in pigment");
    }
}

// ---- normals ------------------------------------------------------------------------------

std::shared_ptr<const NormalPerturbation> Parser::parse_normal_block(const NormalPerturbation* base) {
    const Token open = expect('{', "after normal");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    NormalPerturbation n = base ? *base : NormalPerturbation{};
    parse_normal_body(n, false);
    // A normal with no pattern matters only as a base (`#default { normal { bump_size 1.5 } }`).
    if (n.pattern.is_plain() && n.unsupported.empty() && n.amount == 0.5 && n.accuracy == 0.02 &&
        !n.no_bump_scale && n.normals.empty())
        return nullptr;
    return std::make_shared<NormalPerturbation>(std::move(n));
}

void Parser::parse_normal_body(NormalPerturbation& n, bool entry) {
    auto unsupported = [&](const Token& t) {
        if (n.unsupported.empty()) {
            n.unsupported = t.text;
            n.where = loc_of(t);
        }
    };
    for (;;) {
        if (entry && peek().is(']')) return;
        Token t = next();
        if (t.is('}')) {
            if (entry) error(t, "expected ']' to close the map entry");
            return;
        }
        if (t.kind == TokKind::End) error(t, "unexpected end of file: missing '}'");
        if (t.kind == TokKind::Ident && t.sym) {
            if (auto* np = std::get_if<std::shared_ptr<const NormalPerturbation>>(&t.sym->data)) {
                const bool uv = n.uv_mapping;
                n = *np ? **np : NormalPerturbation{};
                n.uv_mapping = n.uv_mapping || uv;
                continue;
            }
        }
        if (t.kind == TokKind::Number || t.kind == TokKind::Ident || t.is('(') || t.is('-')) {
            unget(t);
            n.amount = parse_float();  // the bump size after a pattern or identifier
            continue;
        }
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in normal");
        if (is_unsupported_pattern_keyword(t.kw)) {
            unsupported(t);
            if (entry) skip_to_entry_end();
            else skip_rest_of_block(1);
            return;
        }
        if (pattern_from_name(t.text) != PatternType::Count) {
            const auto keep = n.pattern.warps;
            n.pattern = Pattern{};
            parse_pattern_keyword(t, n.pattern);
            n.pattern.warps = keep;
            n.normals.clear();
            n.slope_map.clear();
            if (n.pattern.type == PatternType::image_map) error(t, "image_map can only be used in a pigment (bump_map in a normal)");
            if (n.pattern.type == PatternType::bump_map && image_bump_size_) n.amount = *image_bump_size_;
            if (pattern_info(n.pattern.type).flags & (kTodo | kAverage)) unsupported(t);
            if (const int count = pattern_info(n.pattern.type).list_items()) {
                int i = 0;
                while (i < count && peek().is(Kw::k_normal)) {
                    next();
                    n.normals.push_back({double(i), parse_normal_block(default_layer().normal.get())});
                    optional_comma();
                    ++i;
                }
                if (i > 0)
                    for (; i < count; ++i) n.normals.push_back({double(i), nullptr});
            }
            optional_comma();
            if (starts_expression(peek()) && !peek().is('<')) n.amount = parse_float();
            continue;
        }
        if (parse_pattern_modifier(t, n.pattern)) continue;
        switch (t.kw) {
            case Kw::k_uv_mapping:
                n.uv_mapping = true;
                n.pattern.warps.clear();
                continue;
            case Kw::k_bump_size: n.amount = parse_float(); continue;
            case Kw::k_accuracy: n.accuracy = parse_float(); continue;
            case Kw::k_no_bump_scale: n.no_bump_scale = optional_bool(); continue;
            case Kw::k_slope_map: {
                const Token open = expect('{', "after slope_map");
                BarrierScope blocks(*this, false);
                DepthGuard guard(*this, open);
                n.slope_map.clear();
                if (const BlendMapVal* m = map_identifier(*this, BlendMapVal::Kind::Slope, "slope_map"))
                    n.slope_map = m->slopes;
                else
                    parse_map_entries(open, "slope_map", [&](double v) { n.slope_map.push_back({v, parse_vector2()}); });
                continue;
            }
            case Kw::k_normal_map: {
                if (pattern_info(n.pattern.type).list_items()) error(t, "cannot use normal_map with this pattern type");
                const Token open = expect('{', "after normal_map");
                BarrierScope blocks(*this, false);
                DepthGuard guard(*this, open);
                n.normals.clear();
                if (const BlendMapVal* m = map_identifier(*this, BlendMapVal::Kind::Normal, "normal_map")) {
                    n.normals = m->normals;
                    continue;
                }
                parse_map_entries(open, "normal_map", [&](double v) {
                    // entries start from the #default normal, as POV-Ray's do
                    NormalPerturbation e = default_layer().normal ? *default_layer().normal : NormalPerturbation{};
                    parse_normal_body(e, true);
                    const bool flat = e.pattern.is_plain() && e.unsupported.empty();
                    n.normals.push_back({v, flat ? nullptr : std::make_shared<NormalPerturbation>(std::move(e))});
                }, (pattern_info(n.pattern.type).flags & kAverage) != 0);
                continue;
            }
            case Kw::k_color_map: case Kw::k_colour_map: case Kw::k_pigment_map:
                error(t, t.text + " cannot be used in a normal");
            default: break;
        }
        error(t, "unexpected '" + t.text + "' in normal");
    }
}

// ---- textures -----------------------------------------------------------------------------

namespace {
std::shared_ptr<const Pigment> unsupported_pigment(const Token& t, const std::string& what) {
    auto p = std::make_shared<Pigment>();
    p->unsupported = what;
    p->where = loc_of(t);
    return p;
}
}  // namespace

std::shared_ptr<const Texture> Parser::parse_texture_block() {
    const Token open = expect('{', "after texture");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Texture tex;
    tex.layers.push_back(default_layer());
    parse_texture_body(tex, false);
    if (tex.patterned() && tex.map.empty()) error(open, "a patterned texture needs a texture_map");
    return std::make_shared<Texture>(std::move(tex));
}

void Parser::parse_texture_body(Texture& tex, bool entry) {
    for (;;) {
        if (entry && peek().is(']')) return;
        Token t = next();
        if (t.is('}')) {
            if (entry) error(t, "expected ']' to close the map entry");
            return;
        }
        if (t.kind == TokKind::End) error(t, "unexpected end of file: missing '}'");
        if (t.kind == TokKind::Ident && t.sym) {
            if (auto* tp = std::get_if<std::shared_ptr<const Texture>>(&t.sym->data)) {
                const bool uv = tex.uv_mapping;
                tex = **tp;
                tex.uv_mapping = tex.uv_mapping || uv;
                continue;
            }
        }
        if (t.kind != TokKind::Keyword)
            error(t, "unexpected " + std::string(t.kind == TokKind::Ident ? "identifier '" + t.text + "'" : "token") +
                         " in texture");
        Transform tr;
        if (parse_transform_item(t, tr)) {
            transform_layers(tex, tr);
            continue;
        }
        if (t.is(Kw::k_tiles)) {
            parse_tiles(tex);
            continue;
        }
        if (t.is(Kw::k_uv_mapping)) {  // the rest of the block is the uv-mapped texture
            tex.uv_mapping = true;
            continue;
        }
        if (!tex.patterned()) {
            TextureLayer& top = tex.layers.front();
            switch (t.kw) {
                case Kw::k_pigment: top.pigment = parse_pigment_block(*top.pigment); continue;
                case Kw::k_finish: top.finish = parse_finish_block(*top.finish); continue;
                case Kw::k_normal: top.normal = parse_normal_block(top.normal.get()); continue;
                default: break;
            }
        } else if (t.is(Kw::k_pigment) || t.is(Kw::k_finish) || t.is(Kw::k_normal)) {
            error(t, t.text + " cannot be added to a patterned texture");
        }
        if (is_unsupported_pattern_keyword(t.kw)) {
            // patterned textures povtrace does not draw yet (material_map, tiles, ...)
            if (entry) skip_to_entry_end();
            else skip_rest_of_block(1);
            tex = Texture{};
            tex.layers.assign(1, default_layer());
            tex.layers.front().pigment = unsupported_pigment(t, "texture " + t.text);
            return;
        }
        if (pattern_from_name(t.text) != PatternType::Count) {
            auto pat = std::make_shared<Pattern>();
            if (tex.pattern) pat->warps = tex.pattern->warps;
            parse_pattern_keyword(t, *pat);
            if (pattern_info(pat->type).flags & kNormalOnly) error(t, t.text + " can only be used in a normal");
            if (pat->type == PatternType::image_map) error(t, "image_map can only be used in a pigment (image_pattern in a texture)");
            if (pattern_info(pat->type).flags & kTodo) {
                tex.layers.assign(1, default_layer());
                tex.layers.front().pigment = unsupported_pigment(t, "texture " + t.text);
            }
            tex.map.clear();
            if (const int count = pattern_info(pat->type).list_items()) {
                int i = 0;
                while (i < count && peek().is(Kw::k_texture)) {
                    next();
                    tex.map.push_back({double(i), parse_texture_block()});
                    optional_comma();
                    ++i;
                }
                auto dflt = std::make_shared<Texture>();
                dflt->layers.push_back(default_layer());
                for (; i < count; ++i) tex.map.push_back({double(i), dflt});
            }
            tex.pattern = pat;
            continue;
        }
        if (tex.patterned()) {
            auto pat = std::make_shared<Pattern>(*tex.pattern);
            if (parse_pattern_modifier(t, *pat)) {
                tex.pattern = pat;
                continue;
            }
            if (t.is(Kw::k_texture_map)) {
                if (pattern_info(pat->type).list_items()) error(t, "cannot use texture_map with this pattern type");
                const Token open = expect('{', "after texture_map");
                BarrierScope blocks(*this, false);
                DepthGuard guard(*this, open);
                tex.map.clear();
                if (const BlendMapVal* m = map_identifier(*this, BlendMapVal::Kind::Texture, "texture_map")) {
                    tex.map = m->textures;
                    continue;
                }
                parse_map_entries(open, "texture_map", [&](double v) {
                    Texture e;
                    e.layers.push_back(default_layer());
                    parse_texture_body(e, true);
                    tex.map.push_back({v, std::make_shared<Texture>(std::move(e))});
                }, (pattern_info(pat->type).flags & kAverage) != 0);
                continue;
            }
        }
        error(t, "unexpected '" + t.text + "' in texture");
    }
}

// tiles { texture {...}... tile2 texture {...}... } (POV-Ray 3.7 parstxtr.cpp, Parse_Tiles):
// a checker of two textures, the first tile at 1 and tile2 at 0; several textures in one
// tile are layers, the last on top.
void Parser::parse_tiles(Texture& tex) {
    const Token open = expect('{', "after tiles");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    auto tile = [&]() -> std::shared_ptr<const Texture> {
        std::shared_ptr<const Texture> layered;
        while (peek().is(Kw::k_texture)) {
            const Token kw = next();
            auto t = parse_texture_block();
            if (!layered) {
                layered = t;
                continue;
            }
            if (layered->patterned() || t->patterned()) error(kw, "layering a patterned texture is not supported yet");
            auto both = std::make_shared<Texture>(*t);
            both->layers.insert(both->layers.end(), layered->layers.begin(), layered->layers.end());
            layered = both;
        }
        return layered;
    };
    auto first = tile();
    if (!first) error(open, "first texture missing from tiles");
    const Token t2 = next();
    if (!t2.is(Kw::k_tile2)) error(t2, "expected tile2 in tiles");
    auto second = tile();
    if (!second) {
        auto d = std::make_shared<Texture>();
        d->layers.push_back(default_layer());
        second = d;
    }
    expect('}', "to close tiles");
    auto pat = std::make_shared<Pattern>();
    pat->type = PatternType::checker;
    pat->frequency = 0.0;  // a list pattern
    tex = Texture{};
    tex.pattern = pat;
    tex.map = {{0.0, second}, {1.0, first}};
}

// Transforms a texture written in world space along with the object it is on (POV-Ray's
// Transform_Textures): the patterns of a plain texture's pigment and normal, or a patterned
// texture's own pattern (its entries see the point as that pattern moved it).
void transform_layers(Texture& tex, const Transform& t) {
    if (tex.uv_mapping) return;  // POV-Ray leaves uv-mapped textures in uv space
    if (tex.pattern) {
        auto p = std::make_shared<Pattern>(*tex.pattern);
        p->add_transform(t);
        tex.pattern = p;
        return;
    }
    for (auto& l : tex.layers) {
        if (l.pigment && !l.pigment->solid() && !l.pigment->uv_mapping) {
            auto p = std::make_shared<Pigment>(*l.pigment);
            p->pattern.add_transform(t);
            l.pigment = p;
        }
        if (l.normal && !l.normal->uv_mapping) {
            auto n = std::make_shared<NormalPerturbation>(*l.normal);
            n->pattern.add_transform(t);
            l.normal = n;
        }
    }
}

}  // namespace pov::parse
