// pigment, finish, normal, texture, interior, material, color_map and transform blocks.
// Patterns the renderer cannot draw yet are parsed (their block is consumed) and kept
// as "unsupported" so that only their use in the final scene is an error.
#include <cmath>

#include "parser/parser.hpp"

namespace pov::parse {

namespace {
bool is_pattern_keyword(Kw k) {
    switch (k) {
        case Kw::k_agate: case Kw::k_average: case Kw::k_boxed: case Kw::k_bozo: case Kw::k_brick:
        case Kw::k_bumps: case Kw::k_cells: case Kw::k_crackle: case Kw::k_cylindrical: case Kw::k_dents:
        case Kw::k_facets: case Kw::k_function: case Kw::k_granite: case Kw::k_hexagon: case Kw::k_image_map:
        case Kw::k_image_pattern: case Kw::k_julia: case Kw::k_leopard: case Kw::k_magnet: case Kw::k_mandel:
        case Kw::k_marble: case Kw::k_onion: case Kw::k_pavement: case Kw::k_pigment_map: case Kw::k_planar:
        case Kw::k_quilted: case Kw::k_radial: case Kw::k_ripples: case Kw::k_slope: case Kw::k_spherical:
        case Kw::k_spiral1: case Kw::k_spiral2: case Kw::k_spotted: case Kw::k_square: case Kw::k_tiling:
        case Kw::k_toroidal: case Kw::k_triangular: case Kw::k_waves: case Kw::k_wood: case Kw::k_wrinkles:
        case Kw::k_density_file: case Kw::k_object: case Kw::k_pattern: case Kw::k_pigment_pattern:
        case Kw::k_bump_map: case Kw::k_normal_map: case Kw::k_slope_map: case Kw::k_texture_map:
        case Kw::k_material_map: case Kw::k_tiles: case Kw::k_uv_mapping: case Kw::k_tile2: case Kw::k_checker:
        case Kw::k_gradient:
            return true;
        default: return false;
    }
}

// Pattern modifiers the renderer does not implement: using them makes the pattern unsupported.
bool is_unsupported_pattern_modifier(Kw k) {
    switch (k) {
        case Kw::k_turbulence: case Kw::k_octaves: case Kw::k_omega: case Kw::k_lambda: case Kw::k_warp:
        case Kw::k_frequency: case Kw::k_phase: case Kw::k_ramp_wave: case Kw::k_triangle_wave:
        case Kw::k_sine_wave: case Kw::k_scallop_wave: case Kw::k_cubic_wave: case Kw::k_poly_wave:
        case Kw::k_noise_generator: case Kw::k_agate_turb: case Kw::k_brick_size: case Kw::k_mortar:
        case Kw::k_metric: case Kw::k_offset: case Kw::k_solid: case Kw::k_interpolate: case Kw::k_map_type:
        case Kw::k_once: case Kw::k_use_color: case Kw::k_use_colour: case Kw::k_use_index: case Kw::k_use_alpha:
            return true;
        default: return false;
    }
}

Transform transform_scale(Parser& p, const Token& t) {
    Vec3 s = p.parse_vector3();
    for (int i = 0; i < 3; ++i)
        if (s[i] == 0.0) {
            p.warning(t, "scale by 0 changed to 1");
            s[i] = 1.0;
        }
    return Transform::scale(s);
}
}  // namespace

bool Parser::parse_transform_item(const Token& t, Transform& out) {
    if (t.kind != TokKind::Keyword) return false;
    switch (t.kw) {
        case Kw::k_translate: out = out.then(Transform::translate(parse_vector3())); return true;
        case Kw::k_rotate: out = out.then(Transform::rotate(parse_vector3())); return true;
        case Kw::k_scale: out = out.then(transform_scale(*this, t)); return true;
        case Kw::k_matrix: {
            expect('<', "to start the 12 matrix values");
            double m[12];
            for (int i = 0; i < 12; ++i) {
                if (i) optional_comma();
                m[i] = parse_vector_component();
            }
            accept(',');
            expect('>', "after the 12 matrix values");
            try {
                out = out.then(Transform::from_pov_matrix(m));
            } catch (const std::domain_error&) {
                error(t, "singular matrix");
            }
            return true;
        }
        case Kw::k_transform: {
            const Token& p = peek();
            if (p.is('{')) {
                out = out.then(parse_transform_block());
            } else {
                Token id = next();
                if (id.kind != TokKind::Ident || !id.sym ||
                    !std::holds_alternative<std::shared_ptr<const Transform>>(id.sym->data))
                    error(id, "expected a transform identifier or '{' after transform");
                out = out.then(*std::get<std::shared_ptr<const Transform>>(id.sym->data));
            }
            return true;
        }
        default: return false;
    }
}

Transform Parser::parse_transform_block() {
    const Token open = expect('{', "after transform");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Transform tr;
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::Ident && t.sym && std::holds_alternative<std::shared_ptr<const Transform>>(t.sym->data)) {
            tr = tr.then(*std::get<std::shared_ptr<const Transform>>(t.sym->data));
            continue;
        }
        if (t.is(Kw::k_inverse)) {
            tr = tr.inverse();
            continue;
        }
        if (!parse_transform_item(t, tr)) error(t, "unexpected '" + t.text + "' in transform");
    }
    return tr;
}

void Parser::skip_rest_of_block(int depth) {
    while (depth > 0) {
        Token t = next();
        if (t.kind == TokKind::End) error(t, "unexpected end of file: missing '}'");
        if (t.is('{')) ++depth;
        if (t.is('}')) --depth;
    }
}

void Parser::skip_block(const Token& keyword) {
    Token open = next();
    if (!open.is('{')) error(open, "expected '{' after " + keyword.text);
    skip_rest_of_block(1);
}

void Parser::skip_parenthesised(const Token& keyword) {
    const Token open = next();
    if (!open.is('(')) error(open, "expected '(' after " + keyword.text);
    for (int depth = 1; depth > 0;) {
        const Token p = next();
        if (p.kind == TokKind::End) error(open, "unexpected end of file in '(' ... ')'");
        if (p.is('(')) ++depth;
        if (p.is(')')) --depth;
    }
}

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
        const double v1 = parse_float();
        optional_comma();
        const Token& p = peek();
        const bool two = p.kind == TokKind::Number || p.is('(') ||
                         (p.kind == TokKind::Ident && p.sym && std::holds_alternative<double>(p.sym->data));
        if (two) {
            // old two-value form: [a, b color c1 color c2]
            const double v2 = parse_float();
            optional_comma();
            const RGBFT c1 = parse_color();
            optional_comma();
            const RGBFT c2 = parse_color();
            map.entries.push_back({v1, c1});
            map.entries.push_back({v2, c2});
        } else {
            map.entries.push_back({v1, parse_color()});
        }
        expect(']', "to close a color_map entry");
    }
    if (map.entries.size() > 256) warning(open, "color_map with more than 256 entries");
    for (std::size_t i = 1; i < map.entries.size(); ++i)
        if (map.entries[i].value < map.entries[i - 1].value) map.entries[i].value = map.entries[i - 1].value;
    return std::make_shared<ColorMap>(std::move(map));
}

std::shared_ptr<const Pigment> Parser::parse_pigment_block(const Pigment& base) {
    const Token open = expect('{', "after pigment");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Pigment p = base;
    if (p.where.line == 0) p.where = loc_of(open);
    auto unsupported = [&](const Token& t) {
        p.kind = PatternKind::Unsupported;
        p.unsupported = t.text;
        p.where = loc_of(t);
        skip_rest_of_block(1);
    };
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::Ident && t.sym) {
            if (auto* pp = std::get_if<std::shared_ptr<const Pigment>>(&t.sym->data)) {
                p = **pp;
                continue;
            }
        }
        if (t.kind == TokKind::Ident || t.kind == TokKind::Number || t.is('<') || t.is('(') ||
            (t.kind == TokKind::Keyword && starts_color(t) && !is_pattern_keyword(t.kw))) {
            unget(t);
            const RGBFT c = parse_color();
            if (p.kind == PatternKind::Solid || p.kind == PatternKind::Unsupported) {
                p.kind = PatternKind::Solid;
                p.unsupported.clear();
            }
            p.color = c;
            p.where = loc_of(t);
            continue;
        }
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in pigment");
        Transform tr = p.transform;
        if (parse_transform_item(t, tr)) {
            p.transform = tr;
            continue;
        }
        switch (t.kw) {
            case Kw::k_checker: {
                p.kind = PatternKind::Checker;
                p.where = loc_of(t);
                p.checker[0] = RGBFT(RGB(0, 0, 1));  // POV-Ray's default checker colours
                p.checker[1] = RGBFT(RGB(0, 1, 0));
                if (peek().is(Kw::k_pigment)) { unsupported(t); return std::make_shared<Pigment>(p); }
                if (starts_color(peek())) {
                    p.checker[0] = parse_color();
                    optional_comma();
                    if (starts_color(peek())) p.checker[1] = parse_color();
                }
                continue;
            }
            case Kw::k_gradient:
                p.kind = PatternKind::Gradient;
                p.where = loc_of(t);
                p.gradient_axis = parse_vector3();
                continue;
            case Kw::k_color_map:
            case Kw::k_colour_map:
                p.map = *parse_color_map_block();
                p.has_map = true;
                continue;
            case Kw::k_quick_color:
            case Kw::k_quick_colour:
                parse_color();
                continue;
            default: break;
        }
        if (is_pattern_keyword(t.kw) || is_unsupported_pattern_modifier(t.kw)) {
            unsupported(t);
            break;
        }
        error(t, "unexpected '" + t.text + "' in pigment");
    }
    return std::make_shared<Pigment>(p);
}

std::shared_ptr<const Finish> Parser::parse_finish_block(const Finish& base) {
    const Token open = expect('{', "after finish");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Finish f = base;
    f.where = loc_of(open);
    // `finish { F }` (the usual form in generated scenes) is F itself: shared, not copied.
    // An identifier replaces everything before it, so only what follows it can change it.
    std::shared_ptr<const Finish> same;
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::Ident && t.sym) {
            if (auto* fp = std::get_if<std::shared_ptr<const Finish>>(&t.sym->data)) {
                f = **fp;
                same = *fp;
                continue;
            }
        }
        same.reset();
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in finish");
        switch (t.kw) {
            case Kw::k_ambient: f.ambient = parse_color().rgb; break;
            case Kw::k_emission: f.emission = parse_color().rgb; break;
            case Kw::k_diffuse:
                f.diffuse = parse_float();
                optional_comma();
                if (starts_expression(peek()) && !peek().is('<')) f.diffuse_back = parse_float();
                break;
            case Kw::k_brilliance: f.brilliance = parse_float(); break;
            case Kw::k_phong: f.phong = parse_float(); break;
            case Kw::k_phong_size: f.phong_size = parse_float(); break;
            case Kw::k_specular: f.specular = parse_float(); break;
            case Kw::k_roughness: f.roughness = parse_float(); break;
            case Kw::k_metallic: f.metallic = optional_float(1.0); break;
            case Kw::k_conserve_energy: f.conserve_energy = optional_bool(); break;
            case Kw::k_reflection_exponent: f.reflection.exponent = parse_float(); break;
            case Kw::k_reflection: {
                if (!peek().is('{')) {
                    const RGB c = parse_color().rgb;
                    f.reflection.min = f.reflection.max = c;
                    break;
                }
                next();
                const RGB c1 = parse_color().rgb;
                optional_comma();
                bool two = false;
                RGB c2 = c1;
                if (starts_color(peek())) {
                    c2 = parse_color().rgb;
                    two = true;
                }
                f.reflection.min = c1;
                f.reflection.max = c2;
                for (;;) {
                    Token r = next();
                    if (r.is('}')) break;
                    if (r.is(Kw::k_fresnel)) f.reflection.fresnel = optional_bool();
                    else if (r.is(Kw::k_falloff)) f.reflection.falloff = parse_float();
                    else if (r.is(Kw::k_exponent)) f.reflection.exponent = parse_float();
                    else if (r.is(Kw::k_metallic)) f.reflection.metallic = optional_float(1.0);
                    else error(r, "unexpected '" + r.text + "' in reflection");
                }
                if (!two && f.reflection.fresnel) f.reflection.min = RGB(0.0);
                break;
            }
            case Kw::k_crand:
                parse_float();
                f.unsupported = "crand";
                f.where = loc_of(t);
                break;
            case Kw::k_irid:
            case Kw::k_subsurface:
                f.unsupported = t.text;
                f.where = loc_of(t);
                skip_block(t);
                break;
            // Old syntax, applied to the interior as POV-Ray 3.7 does (parstxtr.cpp, Parse_Finish,
            // and parse.cpp, Post_Process); fade_distance/fade_power were never finish items.
            case Kw::k_ior: case Kw::k_refraction: case Kw::k_caustics: {
                const double v = parse_float();
                (t.kw == Kw::k_ior ? f.old_ior : t.kw == Kw::k_caustics ? f.old_caustics : f.old_refraction) = v;
                warning_once("finish-" + t.text, t,
                             "'" + t.text + "' in finish is old syntax: applied to the object's interior, as POV-Ray 3.7 does" +
                                 (t.kw == Kw::k_refraction ? " (it scales the light through the surface; refraction is on without it)"
                                                           : " (write it in interior { })"));
                break;
            }
            case Kw::k_fade_distance: case Kw::k_fade_power:
                error(t, "'" + t.text + "' belongs in interior { }, not in finish (POV-Ray 3.7 refuses it too)");
            default: error(t, "unexpected '" + t.text + "' in finish");
        }
    }
    if (same) return same;
    return std::make_shared<Finish>(f);
}

std::shared_ptr<const NormalPerturbation> Parser::parse_normal_block(const NormalPerturbation* base) {
    const Token open = expect('{', "after normal");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    NormalPerturbation n = base ? *base : NormalPerturbation{};
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::Ident && t.sym) {
            if (auto* np = std::get_if<std::shared_ptr<const NormalPerturbation>>(&t.sym->data)) {
                n = *np ? **np : NormalPerturbation{};
                continue;
            }
        }
        if (t.kind == TokKind::Number || t.kind == TokKind::Ident || t.is('(') || t.is('-')) {
            unget(t);
            parse_float();  // bump size after a pattern or identifier
            continue;
        }
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in normal");
        Transform tr = n.transform;
        if (parse_transform_item(t, tr)) {
            n.transform = tr;
            continue;
        }
        if (t.is(Kw::k_bump_size) || t.is(Kw::k_accuracy)) {
            parse_float();
            continue;
        }
        if (t.is(Kw::k_no_bump_scale)) {
            optional_bool();
            continue;
        }
        if (is_pattern_keyword(t.kw) || is_unsupported_pattern_modifier(t.kw) || t.is(Kw::k_color_map) ||
            t.is(Kw::k_colour_map)) {
            n.unsupported = t.text;
            n.where = loc_of(t);
            skip_rest_of_block(1);
            break;
        }
        error(t, "unexpected '" + t.text + "' in normal");
    }
    if (n.unsupported.empty()) return nullptr;
    return std::make_shared<NormalPerturbation>(n);
}

// Transforms a texture written in world space along with the object it is on.
void transform_layers(Texture& tex, const Transform& t) {
    for (auto& l : tex.layers) {
        if (l.pigment && l.pigment->kind != PatternKind::Solid) {
            auto p = std::make_shared<Pigment>(*l.pigment);
            p->transform = p->transform.then(t);
            l.pigment = p;
        }
        if (l.normal) {
            auto n = std::make_shared<NormalPerturbation>(*l.normal);
            n->transform = n->transform.then(t);
            l.normal = n;
        }
    }
}

std::shared_ptr<const Texture> Parser::parse_texture_block() {
    const Token open = expect('{', "after texture");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Texture tex;
    tex.layers.push_back(default_layer());
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::Ident && t.sym) {
            if (auto* tp = std::get_if<std::shared_ptr<const Texture>>(&t.sym->data)) {
                tex = **tp;
                continue;
            }
        }
        if (t.kind != TokKind::Keyword) error(t, "unexpected " + std::string(t.kind == TokKind::Ident ? "identifier '" + t.text + "'" : "token") + " in texture");
        Transform tr;
        if (parse_transform_item(t, tr)) {
            transform_layers(tex, tr);
            continue;
        }
        TextureLayer& top = tex.layers.front();
        switch (t.kw) {
            case Kw::k_pigment: top.pigment = parse_pigment_block(*top.pigment); continue;
            case Kw::k_finish: top.finish = parse_finish_block(*top.finish); continue;
            case Kw::k_normal: top.normal = parse_normal_block(top.normal.get()); continue;
            default: break;
        }
        if (is_pattern_keyword(t.kw) || is_unsupported_pattern_modifier(t.kw)) {
            // patterned textures (checker texture{..}, texture_map, material_map, ...)
            auto p = std::make_shared<Pigment>();
            p->kind = PatternKind::Unsupported;
            p->unsupported = "texture " + t.text;
            p->where = loc_of(t);
            skip_rest_of_block(1);
            tex.layers.assign(1, default_layer());
            tex.layers.front().pigment = p;
            break;
        }
        error(t, "unexpected '" + t.text + "' in texture");
    }
    return std::make_shared<Texture>(std::move(tex));
}

std::shared_ptr<const Texture> Parser::parse_layered_texture() {
    auto tex = std::make_shared<Texture>(*parse_texture_block());
    while (peek().is(Kw::k_texture)) {
        next();
        auto more = parse_texture_block();
        // layers are stored top first: the texture written last is on top
        std::vector<TextureLayer> layers = more->layers;
        layers.insert(layers.end(), tex->layers.begin(), tex->layers.end());
        tex->layers = std::move(layers);
    }
    return tex;
}

std::shared_ptr<const Interior> Parser::parse_interior_block() {
    const Token open = expect('{', "after interior");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Interior in;
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::Ident && t.sym) {
            if (auto* ip = std::get_if<std::shared_ptr<const Interior>>(&t.sym->data)) {
                in = **ip;
                continue;
            }
        }
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in interior");
        switch (t.kw) {
            case Kw::k_ior: in.ior = parse_float(); break;
            case Kw::k_fade_distance: in.fade_distance = parse_float(); break;
            case Kw::k_fade_power: in.fade_power = parse_float(); break;
            case Kw::k_fade_color: case Kw::k_fade_colour: in.fade_color = parse_color().rgb; break;
            case Kw::k_caustics: in.caustics = parse_float(); break;
            case Kw::k_refraction:  // replaced by the finish's value when the scene is complete, as in POV-Ray
                in.refraction = parse_float();
                warning_once("interior-refraction", t, "'refraction' is old syntax (refraction is on without it)");
                break;
            case Kw::k_dispersion: in.dispersion = parse_float(); break;
            case Kw::k_dispersion_samples: in.dispersion_samples = std::max(2, parse_int("dispersion_samples", -2147483647, 1000000)); break;
            case Kw::k_media: unsupported(t, "media"); skip_block(t); break;
            default: error(t, "unexpected '" + t.text + "' in interior");
        }
    }
    return std::make_shared<Interior>(in);
}

std::shared_ptr<const MaterialVal> Parser::parse_material_block() {
    const Token open = expect('{', "after material");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    MaterialVal m;
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::Ident && t.sym) {
            if (auto* mp = std::get_if<std::shared_ptr<const MaterialVal>>(&t.sym->data)) {
                m = **mp;
                continue;
            }
        }
        Transform tr;
        if (parse_transform_item(t, tr)) {
            if (m.texture) {
                auto tex = std::make_shared<Texture>(*m.texture);
                transform_layers(*tex, tr);
                m.texture = tex;
            }
            continue;
        }
        if (t.is(Kw::k_texture)) {
            auto tex = parse_layered_texture();
            if (m.texture) {
                auto merged = std::make_shared<Texture>(*tex);
                merged->layers.insert(merged->layers.end(), m.texture->layers.begin(), m.texture->layers.end());
                tex = merged;
            }
            m.texture = tex;
        } else if (t.is(Kw::k_interior_texture)) {
            m.interior_texture = parse_layered_texture();
        } else if (t.is(Kw::k_interior)) {
            m.interior = parse_interior_block();
        } else {
            error(t, "unexpected '" + t.text + "' in material");
        }
    }
    return std::make_shared<MaterialVal>(m);
}

}  // namespace pov::parse
