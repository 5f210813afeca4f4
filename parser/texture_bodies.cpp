// Texture blocks and bodies: layers of pigment, normal and finish, or a pattern with a texture
// map or list of textures; tiles; moving a texture with its object. POV-Ray 3.7
// parser/parstxtr.cpp (Parse_Texture, Parse_Tiles) and texture/texture.cpp (Transform_Textures).
#include "parser/pattern_bodies.hpp"

namespace pov::parse {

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
    Token t;
    while (next_body_token(t, entry)) {
        if (take_declared(t, tex)) continue;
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
        if (t.is(Kw::k_material_map)) {
            parse_material_map(t, tex);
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
            skip_body(entry);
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
                close_object_pattern(*pat);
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
                parse_map_block("texture_map", BlendMapVal::Kind::Texture, &BlendMapVal::textures, tex.map,
                                [&] { return parse_texture_entry(); }, (pattern_info(pat->type).flags & kAverage) != 0);
                continue;
            }
        }
        error(t, "unexpected '" + t.text + "' in texture");
    }
}

// A texture_map entry's texture (up to its `]`), from the #default texture.
std::shared_ptr<const Texture> Parser::parse_texture_entry() {
    Texture e;
    e.layers.push_back(default_layer());
    parse_texture_body(e, true);
    return std::make_shared<Texture>(std::move(e));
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
            if (const char* e = layering_error(*layered, *t)) error(kw, e);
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

const char* layering_error(const Texture& below, const Texture& above) {
    if (below.patterned()) return "cannot layer over a patterned texture";
    if (above.patterned()) return "cannot layer a patterned texture over another";
    return nullptr;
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
