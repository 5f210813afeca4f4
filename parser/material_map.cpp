// texture { material_map { [type] "file" [once] [interpolate n] [map_type n] [repeat <u,v>]
// [offset <u,v>] texture {...}... } }: a texture picked per point by an image, POV-Ray 3.7
// parser/parstxtr.cpp (Parse_Material_Map). Stored as a patterned texture whose pattern is the
// image index (tracer/texture/material_map.cpp) and whose map has the textures at 0, 1, 2...;
// like a texture_map's, they are shaded at the point as the material_map's transforms moved it.
#include "parser/parser.hpp"

namespace pov::parse {

void Parser::parse_material_map(const Token& kw, Texture& tex) {
    auto pat = std::make_shared<Pattern>();
    pat->type = PatternType::material_map;
    pat->frequency = 0.0;  // the index goes to the map as it is
    std::vector<std::shared_ptr<const Texture>> materials;
    parse_image_block(kw, *pat, &materials);  // parser/images.cpp
    if (materials.empty()) error(kw, "a material_map needs at least one texture");
    pat->materials = int(materials.size());
    const bool uv = tex.uv_mapping;
    tex = Texture{};
    tex.uv_mapping = uv;
    for (std::size_t i = 0; i < materials.size(); ++i) tex.map.push_back({double(i), materials[i]});
    tex.pattern = pat;
}

}  // namespace pov::parse
