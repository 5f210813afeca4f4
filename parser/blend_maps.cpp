// Colour maps, declared blend maps (#declare M = pigment_map { ... }) and the helpers every map
// shares. POV-Ray 3.7 parser/express.cpp (Parse_Blend_Map, Parse_Colour_Map).
#include <cstdio>

#include "parser/pattern_bodies.hpp"

namespace pov::parse {

void check_entry_order(Parser& p, const Token& at, double prev, double v, const char* map) {
    if (v < prev) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s entry %g after %g: entries are not in ascending order", map, v, prev);
        p.warning(at, buf);
    }
}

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

std::shared_ptr<const BlendMapVal> Parser::parse_blend_map_value(const Token& kw) {
    const Token open = expect('{', ("after " + kw.text).c_str());
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    auto m = std::make_shared<BlendMapVal>();
    switch (kw.kw) {
        case Kw::k_pigment_map:
            m->kind = BlendMapVal::Kind::Pigment;
            parse_map_entries(open, "pigment_map", [&](double v) { m->pigments.push_back({v, parse_pigment_entry()}); });
            break;
        case Kw::k_normal_map:
            m->kind = BlendMapVal::Kind::Normal;
            parse_map_entries(open, "normal_map", [&](double v) { m->normals.push_back({v, parse_normal_entry()}); });
            break;
        case Kw::k_texture_map:
            m->kind = BlendMapVal::Kind::Texture;
            parse_map_entries(open, "texture_map", [&](double v) { m->textures.push_back({v, parse_texture_entry()}); });
            break;
        default:
            m->kind = BlendMapVal::Kind::Slope;
            parse_map_entries(open, "slope_map", [&](double v) { m->slopes.push_back({v, parse_vector2()}); });
            break;
    }
    return m;
}

}  // namespace pov::parse
