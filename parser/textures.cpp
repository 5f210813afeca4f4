// finish, interior, material, layered texture and transform blocks (pigments, normals,
// patterned textures and maps: patterns.cpp).
#include <cmath>

#include "parser/parser.hpp"

namespace pov::parse {

namespace {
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

std::shared_ptr<const Finish> Parser::parse_finish_block(const Finish& base) {
    const Token open = expect('{', "after finish");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Finish f = base;
    f.where = loc_of(open);
    // `finish { F }` (the usual form in generated scenes) is F itself: shared, not copied.
    // An identifier replaces everything before it, so only what follows it can change it.
    std::shared_ptr<const Finish> same;
    // `albedo`: the value is an albedo, turned into POV-Ray's factor at the end of the block
    // (POV-Ray 3.7 parser/parstxtr.cpp, Parse_Finish).
    bool diffuse_albedo = false, phong_albedo = false, specular_albedo = false;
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
                if (accept(Kw::k_albedo)) diffuse_albedo = true;
                f.diffuse = parse_float();
                optional_comma();
                if (starts_expression(peek()) && !peek().is('<')) f.diffuse_back = parse_float();
                break;
            case Kw::k_brilliance: f.brilliance = parse_float(); break;
            case Kw::k_phong:
                if (accept(Kw::k_albedo)) phong_albedo = true;
                f.phong = parse_float();
                break;
            case Kw::k_phong_size: f.phong_size = parse_float(); break;
            case Kw::k_specular:
                if (accept(Kw::k_albedo)) specular_albedo = true;
                f.specular = parse_float();
                break;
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
            case Kw::k_crand: f.crand = parse_float(); break;
            case Kw::k_irid: {  // irid { amount [thickness t] [turbulence v] } (Parse_Finish)
                const Token open = expect('{', "after irid");
                BarrierScope blocks(*this, false);
                DepthGuard guard(*this, open);
                f.irid = parse_float();
                for (;;) {
                    if (accept(Kw::k_thickness)) f.irid_thickness = parse_float();
                    else if (accept(Kw::k_turbulence)) f.irid_turbulence = Vec3(parse_vector3().x);
                    else break;
                }
                expect('}', "to close irid");
                break;
            }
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
    if (diffuse_albedo) {
        f.diffuse *= (f.brilliance + 1.0) / 2.0;
        f.diffuse_back *= (f.brilliance + 1.0) / 2.0;
    }
    if (phong_albedo) f.phong *= (f.phong_size + 1.0) / 2.0;
    if (specular_albedo && f.roughness != 0.0) {
        const double r = 1.0 / f.roughness;  // POV-Ray keeps the exponent
        f.specular *= (r + 2.0) / (4.0 * (2.0 - std::pow(2.0, -r / 2.0)));
    }
    if (same) return same;
    return std::make_shared<Finish>(f);
}

std::shared_ptr<const Texture> Parser::parse_layered_texture() {
    auto tex = std::make_shared<Texture>(*parse_texture_block());
    while (peek().is(Kw::k_texture)) {
        const Token kw = next();
        auto more = parse_texture_block();
        if (tex->patterned() || more->patterned()) error(kw, "layering a patterned texture is not supported yet");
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
            // POV-Ray 3.7 keeps 45 times the written value (parstxtr.cpp); the old finish form
            // (finish { caustics c }) is kept as written (docs/blender.md)
            case Kw::k_caustics: in.caustics = parse_float() * 45.0; break;
            case Kw::k_refraction:  // replaced by the finish's value when the scene is complete, as in POV-Ray
                in.refraction = parse_float();
                warning_once("interior-refraction", t, "'refraction' is old syntax (refraction is on without it)");
                break;
            case Kw::k_dispersion: in.dispersion = parse_float(); break;
            case Kw::k_dispersion_samples: in.dispersion_samples = std::max(2, parse_int("dispersion_samples", -2147483647, 1000000)); break;
            case Kw::k_media: in.media.push_back(parse_media_block()); break;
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
