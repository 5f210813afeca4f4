// sky_sphere, fog and rainbow blocks, read as POV-Ray 3.7's parser reads them
// (docs/atmosphere.md): defaults, the checks it makes and the
// values it stores (rainbow angles converted, fog and rainbow vectors normalised).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "parser/parser.hpp"

namespace pov::parse {

namespace {
constexpr double kEps = 1e-10;

// The declared sky_sphere / fog / rainbow a block may start with (`fog { F ... }`).
template <class T>
const T* declared(const Token& t) {
    if (t.kind != TokKind::Ident || !t.sym) return nullptr;
    const auto* a = std::get_if<std::shared_ptr<const AtmosphereVal>>(&t.sym->data);
    if (!a) return nullptr;
    return std::get_if<T>(&(*a)->item);
}
}  // namespace

std::shared_ptr<const AtmosphereVal> Parser::parse_sky_sphere_block() {
    const Token open = expect('{', "after sky_sphere");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    SkySphere sky;
    if (const SkySphere* d = declared<SkySphere>(peek())) {
        sky = *d;
        next();
    }
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        Transform tr;
        if (parse_transform_item(t, tr)) {
            sky.transform = sky.transform.then(tr);
            continue;
        }
        if (t.is(Kw::k_pigment)) {
            sky.pigments.push_back(parse_pigment_block(Pigment{}));
            continue;
        }
        if (t.is(Kw::k_emission)) {
            sky.emission = parse_color().rgb;
            continue;
        }
        error(t, "unexpected '" + t.text + "' in sky_sphere");
    }
    if (sky.pigments.empty()) error(open, "empty sky_sphere: it needs at least one pigment");
    return std::make_shared<const AtmosphereVal>(AtmosphereVal{sky});
}

std::shared_ptr<const AtmosphereVal> Parser::parse_fog_block() {
    const Token open = expect('{', "after fog");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Fog fog;
    if (const Fog* d = declared<Fog>(peek())) {
        fog = *d;
        next();
    }
    for (;;) {
        const Token& p = peek();
        if (p.is('}')) {
            next();
            break;
        }
        // a colour: `color ...`, `rgb ...`, or a colour identifier
        const bool colour_id = p.kind == TokKind::Ident && p.sym && std::holds_alternative<VecVal>(p.sym->data) &&
                               std::get<VecVal>(p.sym->data).color;
        if (colour_id || (p.kind == TokKind::Keyword && starts_color(p) && !starts_expression(p))) {
            fog.color = parse_color();
            continue;
        }
        if (starts_expression(p)) {  // POV-Ray's old syntax: the distance without its keyword
            const Token at = p;
            warning(at, "fog: write 'distance' before the fog distance");
            fog.distance = parse_float();
            continue;
        }
        Token t = next();
        Transform tr;
        const bool translate = t.is(Kw::k_translate);
        if (parse_transform_item(t, tr)) {
            if (translate)
                warning(t, "a fog's up vector cannot be translated; translate ignored");
            else
                fog.up = tr.vector(fog.up);
            continue;
        }
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in fog");
        switch (t.kw) {
            case Kw::k_distance: fog.distance = parse_float(); break;
            case Kw::k_fog_type: {
                const Token at = peek();
                const double v = parse_float();
                const int type = whole(v, at, "fog_type", -1000000, 1000000);
                // POV-Ray 3.7 warns "Unknown fog type." and renders it as constant fog (checked:
                // fog_type 3 gives the image of fog_type 1).
                if (type != 1 && type != 2) {
                    warning(at, "unknown fog_type " + std::to_string(type) + " (1 constant, 2 ground fog); read as 1, as POV-Ray does");
                    fog.type = 1;
                } else {
                    fog.type = type;
                }
                break;
            }
            case Kw::k_fog_alt: fog.alt = parse_float(); break;
            case Kw::k_fog_offset: fog.offset = parse_float(); break;
            case Kw::k_turb_depth: fog.turb_depth = parse_float(); break;
            case Kw::k_up: fog.up = parse_vector3(); break;
            case Kw::k_turbulence:
                fog.turbulent = true;
                fog.turbulence = parse_vector3();
                break;
            case Kw::k_octaves: {
                fog.turbulent = true;
                const Token at = peek();
                fog.octaves = std::clamp(whole(parse_float(), at, "octaves", -1000000, 1000000), 1, 10);
                break;
            }
            case Kw::k_omega:
                fog.turbulent = true;
                fog.omega = parse_float();
                break;
            case Kw::k_lambda:
                fog.turbulent = true;
                fog.lambda = parse_float();
                break;
            default: error(t, "unexpected '" + t.text + "' in fog");
        }
    }
    const double len = glm::length(fog.up);
    if (!(len > 0.0)) error(open, "fog: the up vector is zero");
    fog.up /= len;
    if (fog.type == 2 && std::abs(fog.alt) <= 0.0 && std::abs(fog.distance) > kEps)
        error(open, "ground fog (fog_type 2) needs a non-zero fog_alt");
    return std::make_shared<const AtmosphereVal>(AtmosphereVal{fog});
}

std::shared_ptr<const AtmosphereVal> Parser::parse_rainbow_block() {
    const Token open = expect('{', "after rainbow");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    // While parsing, `angle` and `width` hold what was written (degrees) and arc/falloff
    // angles are converted as they are read; the conversions at the end then apply to the
    // whole result. As in POV-Ray they apply again to the converted values of a declared
    // rainbow copied with `rainbow { R ... }`.
    Rainbow rb;
    if (const Rainbow* d = declared<Rainbow>(peek())) {
        rb = *d;
        next();
    }
    bool falloff_given = false, arc_given = false;
    Token arc_tok = open;
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in rainbow");
        switch (t.kw) {
            case Kw::k_angle: rb.angle = parse_float(); break;
            case Kw::k_width: rb.width = parse_float(); break;
            case Kw::k_direction: rb.antisolar = parse_vector3(); break;
            case Kw::k_up: rb.up = parse_vector3(); break;
            case Kw::k_distance: rb.distance = parse_float(); break;
            case Kw::k_jitter: rb.jitter = parse_float(); break;
            case Kw::k_color_map:
            case Kw::k_colour_map:
                rb.color_map = *parse_color_map_block();
                rb.has_color_map = true;
                break;
            case Kw::k_falloff_angle: {
                const Token at = peek();
                const double deg = parse_float();
                if (deg < 0.0 || deg > 360.0) error(at, "rainbow falloff_angle must be 0 to 360 degrees");
                rb.falloff_angle = deg * std::numbers::pi / 360.0;
                falloff_given = true;
                break;
            }
            case Kw::k_arc_angle: {
                arc_tok = peek();
                const double deg = parse_float();
                if (deg < 0.0 || deg > 360.0) error(arc_tok, "rainbow arc_angle must be 0 to 360 degrees");
                rb.arc_angle = deg * std::numbers::pi / 360.0;
                arc_given = true;
                break;
            }
            default: error(t, "unexpected '" + t.text + "' in rainbow");
        }
    }
    if (arc_given && !falloff_given) rb.falloff_angle = rb.arc_angle;
    if (rb.arc_angle < rb.falloff_angle) error(arc_tok, "rainbow arc_angle is smaller than its falloff_angle");
    rb.falloff_width = rb.arc_angle - rb.falloff_angle;
    if (std::abs(glm::dot(rb.antisolar, rb.antisolar)) < kEps) error(open, "the rainbow's direction vector is zero");
    if (std::abs(glm::dot(rb.up, rb.up)) < kEps) error(open, "the rainbow's up vector is zero");
    rb.antisolar = glm::normalize(rb.antisolar);
    rb.up = glm::normalize(rb.up);
    if (std::abs(1.0 - std::abs(glm::dot(rb.up, rb.antisolar))) < kEps)
        error(open, "the rainbow's up and direction vectors are parallel");
    rb.right = glm::normalize(glm::cross(rb.up, rb.antisolar));
    rb.up = glm::normalize(glm::cross(rb.antisolar, rb.right));
    rb.angle = (rb.angle - 0.5 * rb.width) * std::numbers::pi / 180.0;
    rb.width = rb.width * std::numbers::pi / 180.0;
    return std::make_shared<const AtmosphereVal>(AtmosphereVal{rb});
}

void Parser::add_atmosphere(const Token& kw, const AtmosphereVal& item) {
    Atmosphere& a = scene_.atmosphere;
    if (const auto* s = std::get_if<SkySphere>(&item.item)) {
        if (a.sky_sphere) warning(kw, "only one sky_sphere is allowed; the last one is used, as in POV-Ray");
        a.sky_sphere = std::make_shared<const SkySphere>(*s);
        for (const auto& p : s->pigments) {  // a pattern povtrace cannot draw is reported
            Texture t;
            t.layers.push_back(TextureLayer{p, default_layer().finish, nullptr});
            check_texture(&t);
        }
    } else if (const auto* f = std::get_if<Fog>(&item.item)) {
        a.fogs.push_back(*f);
    } else if (const auto* r = std::get_if<Rainbow>(&item.item)) {
        a.rainbows.push_back(*r);
    }
}

}  // namespace pov::parse
