// image_map { ... } (pigment), bump_map { ... } (normal) and image_pattern { ... } (pattern):
// the file type, the file (found like an #include file), its gamma/premultiplied options and
// the lookup parameters. POV-Ray 3.7 parser/parstxtr.cpp (Parse_Image, Parse_Image_Map,
// Parse_Bump_Map, Parse_Image_Pattern). The image is read here, once per file and decoding
// (Parser::image_files_), so that a bad file is reported where it is named; the scene keeps
// the prepared tex::ImageMap (Pattern::image).
#include <filesystem>

#include "parser/parser.hpp"
#include "tracer/texture/image_map.hpp"

namespace pov::parse {

namespace fs = std::filesystem;

namespace {
struct TypeKeyword {
    Kw kw;
    tex::ImageFileType type;
    const char* ext;  // tried after the name as written, as POV-Ray does
};
constexpr TypeKeyword kTypes[] = {
    {Kw::k_png, tex::ImageFileType::Png, ".png"},   {Kw::k_gif, tex::ImageFileType::Gif, ".gif"},
    {Kw::k_tga, tex::ImageFileType::Tga, ".tga"},   {Kw::k_iff, tex::ImageFileType::Iff, ".iff"},
    {Kw::k_ppm, tex::ImageFileType::Ppm, ".ppm"},   {Kw::k_pgm, tex::ImageFileType::Pgm, ".pgm"},
    {Kw::k_jpeg, tex::ImageFileType::Jpeg, ".jpg"}, {Kw::k_tiff, tex::ImageFileType::Tiff, ".tif"},
    {Kw::k_sys, tex::ImageFileType::Png, ".png"},  // POV-Ray's "system" format is PNG on Unix
    {Kw::k_exr, tex::ImageFileType::Exr, ".exr"},   {Kw::k_hdr, tex::ImageFileType::Hdr, ".hdr"},
};

std::string key_of(const tex::ImageGammaOptions& o, const std::string& path) {
    std::string k = path + '\n' + std::to_string(int(o.type)) + ' ' + std::to_string(o.colour_context) + ' ' +
                    std::to_string(o.legacy_assumed_gamma) + ' ' + (o.working_gamma ? std::to_string(*o.working_gamma) : "-");
    if (o.user_gamma) k += " g" + std::to_string(int(o.user_gamma->kind)) + ':' + std::to_string(o.user_gamma->gamma);
    if (o.user_premultiplied) k += " p" + std::to_string(*o.user_premultiplied);
    return k;
}
}  // namespace

// [type] "file" [gamma ...] [premultiplied ...]: the image file, read once per file and decoding.
std::shared_ptr<const tex::ImageMap> Parser::parse_image_file(const Token& kw, PatternType type) {
    // [type] "file"
    tex::ImageGammaOptions opt;
    const char* ext = nullptr;
    bool have_type = false;
    if (peek().kind == TokKind::Keyword) {
        for (const TypeKeyword& k : kTypes)
            if (peek().is(k.kw)) {
                next();
                opt.type = k.type;
                ext = k.ext;
                have_type = true;
                break;
            }
    }
    const Token name_tok = peek();
    if (!have_type && name_tok.kind != TokKind::String && !(name_tok.kind == TokKind::Ident && name_tok.sym))
        error(name_tok, "expected an image file type (png, gif, tga, iff, ppm, pgm, jpeg, tiff, sys, exr, hdr) "
                        "or a file name in " + kw.text);
    const std::string name = parse_string();
    if (!have_type) {
        const auto t = tex::image_type_from_extension(name);
        if (!t) error(name_tok, "cannot tell the image file type of \"" + name + "\": give png, gif, tga, iff, ppm, pgm, jpeg, tiff, sys, exr or hdr before it");
        opt.type = *t;
    }
    // options of the file itself (Parse_Image: right after the name)
    for (;;) {
        if (accept(Kw::k_gamma)) {
            if (accept(Kw::k_srgb)) {
                opt.user_gamma = tex::GammaCurve::srgb();
            } else {
                const Token g = peek();
                const double v = parse_float();
                if (!(v > 0.0)) error(g, "the image gamma must be greater than 0");
                opt.user_gamma = tex::GammaCurve::power(v);
            }
        } else if (accept(Kw::k_premultiplied)) {
            opt.user_premultiplied = optional_bool();
        } else {
            break;
        }
    }
    opt.working_gamma = scene_.working_gamma();
    opt.legacy_assumed_gamma = scene_.version < 3.7 && scene_.settings.assumed_gamma.has_value();
    opt.colour_context = type == PatternType::image_map;

    // the file, as #include finds it, then with the type's extension
    const SourceFile* from = sources_.empty() ? nullptr : sources_.back().file;
    std::string path = find_include(name, from, false);
    if (path.empty() && ext && fs::path(name).extension().empty()) path = find_include(name + ext, from, false);
    if (path.empty()) error(name_tok, "cannot find image file \"" + name + "\"");
    std::error_code ec;
    const fs::path canon = fs::weakly_canonical(path, ec);
    const std::string key = key_of(opt, ec ? path : canon.string());
    auto it = image_files_.find(key);
    if (it == image_files_.end()) {
        std::string err;
        std::optional<tex::ImageMap> m = tex::load_image_map(path, opt, err);
        if (!m) error(name_tok, err);  // names the file and says why
        it = image_files_.emplace(key, std::make_shared<const tex::ImageMap>(std::move(*m))).first;
    }
    return it->second;
}

void Parser::parse_image_block(const Token& kw, Pattern& pat, std::vector<std::shared_ptr<const Texture>>* materials) {
    const Token open = expect('{', ("after " + kw.text).c_str());
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    const PatternType type = pat.type;
    image_bump_size_.reset();

    std::shared_ptr<const tex::ImageMap> base;
    if (peek().is(Kw::k_function)) {  // an image computed from a function (parser/function_image.cpp)
        base = parse_function_image(next());
    } else {
        base = parse_image_file(kw, type);
    }
    tex::ImageMap m = *base;
    bool changed = materials != nullptr;  // material_map: use None
    m.use = materials ? tex::ImageUse::None : tex::ImageUse::Colour;

    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::End) error(t, "unexpected end of file: missing '}'");
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in " + kw.text);
        if (materials && t.is(Kw::k_texture)) {
            materials->push_back(parse_texture_block());
            continue;
        }
        if (materials && !materials->empty()) error(t, "expected a texture or '}' in " + kw.text);
        if (materials && !(t.is(Kw::k_once) || t.is(Kw::k_interpolate) || t.is(Kw::k_map_type) || t.is(Kw::k_repeat) ||
                           t.is(Kw::k_offset) || t.is(Kw::k_gamma) || t.is(Kw::k_premultiplied)))
            error(t, "unexpected '" + t.text + "' in " + kw.text);
        changed = true;
        switch (t.kw) {
            case Kw::k_map_type: {
                const int v = parse_int("map_type", 0, 7);
                if (v != 0 && v != 1 && v != 2 && v != 5) error(t, "map_type " + std::to_string(v) + " is not supported (0, 1, 2 and 5 are)");
                m.map_type = v;
                break;
            }
            case Kw::k_interpolate: {
                // 2 bilinear, 3 bicubic, 4 normalised distance; an image_map takes only these
                // (POV-Ray's "Invalid interpolate value"), the others also 0 (none). POV-Ray's
                // lookups leave other values undefined: an error here.
                const Token v_tok = peek();
                const int v = parse_int("interpolate", 0, 1000);
                if (!(v >= 2 && v <= 4) && !(v == 0 && type != PatternType::image_map) && !materials)
                    error(v_tok, "invalid interpolate value " + std::to_string(v) +
                                     (type == PatternType::image_map ? " (2, 3 or 4)" : " (0, 2, 3 or 4)"));
                m.interpolate = v;
                break;
            }
            case Kw::k_repeat: {
                const Token v_tok = peek();
                const Vec2 r = parse_vector2();
                if (!(r.x > 0.0) || !(r.y > 0.0)) error(v_tok, "zero or negative image repeat vector");
                tex::set_repeat(m, r.x, r.y);
                break;
            }
            case Kw::k_offset: {
                const Vec2 o = parse_vector2();
                tex::set_offset(m, o.x, o.y);
                break;
            }
            case Kw::k_once: m.once = true; break;
            case Kw::k_filter: case Kw::k_transmit: {
                if (type == PatternType::bump_map) error(t, t.text + " cannot be used in a bump_map");
                const bool filter = t.is(Kw::k_filter);
                if (accept(Kw::k_all)) {
                    const double v = parse_float();
                    filter ? tex::set_all_filter(m, v) : tex::set_all_transmit(m, v);
                } else {
                    const Token it_tok = peek();
                    const int idx = parse_int("palette index", 0, 255);
                    optional_comma();
                    const double v = parse_float();
                    const bool ok = filter ? tex::set_index_filter(m, idx, v) : tex::set_index_transmit(m, idx, v);
                    if (!ok)
                        error(it_tok, m.indexed ? "palette index " + std::to_string(idx) + " is beyond the image's " +
                                                      std::to_string(m.colour_map.size()) + " colours"
                                                : t.text + " with a palette index needs a palette image (use " + t.text + " all)");
                }
                break;
            }
            case Kw::k_use_index:
                m.use = type == PatternType::image_pattern ? tex::ImageUse::Index : tex::ImageUse::None;
                break;
            case Kw::k_use_color: case Kw::k_use_colour: m.use = tex::ImageUse::Colour; break;
            case Kw::k_use_alpha:
                if (type != PatternType::image_pattern) error(t, "use_alpha can only be used in an image_pattern");
                m.use = tex::ImageUse::Alpha;
                break;
            case Kw::k_bump_size:
                if (type != PatternType::bump_map) error(t, "bump_size in " + kw.text + ": only a bump_map has one");
                image_bump_size_ = parse_float();
                break;
            case Kw::k_gamma: case Kw::k_premultiplied:
                error(t, t.text + " must follow the image file name");
            default:
                error(t, "unexpected '" + t.text + "' in " + kw.text);
        }
    }
    pat.image = changed ? std::make_shared<const tex::ImageMap>(std::move(m)) : base;
}

}  // namespace pov::parse
