// text { ttf "file" | internal N, "string", depth, <offset> modifiers }, as POV-Ray 3.7's
// Parse_TrueType (source/backend/parser/parse.cpp) builds it: a union of one glyph prism per
// character, placed by the font's metrics and kerning, the whole turned by the tiny rotation
// <0.001, 0.001, 0.001> degrees POV-Ray applies against cracks along axes.
#include <filesystem>
#include <fstream>
#include <iterator>

#include "parser/parser.hpp"
#include "parser/text.hpp"

namespace pov::parse {

namespace fs = std::filesystem;

std::shared_ptr<const font::Font> Parser::load_font(const std::string& path, const Token& where) {
    auto it = fonts_.find(path);
    if (it != fonts_.end()) return it->second;
    std::ifstream in(path, std::ios::binary);
    if (!in) error(where, "cannot open font file \"" + path + "\"");
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
        auto f = std::make_shared<const font::Font>(std::move(bytes), utf8_);
        fonts_[path] = f;
        return f;
    } catch (const font::FontError& e) {
        error(where, "font file \"" + path + "\": " + e.what());
    }
}

namespace {

// POV-Ray's string to character codes: bytes (charset ascii, the default) or UTF-8.
std::u32string characters(const std::string& s, bool utf8) {
    std::u32string out;
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (!utf8 || c < 0x80) {
            out += char32_t(c);
            ++i;
            continue;
        }
        int n = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
        char32_t v = n == 3 ? c & 0x07u : n == 2 ? c & 0x0Fu : c & 0x1Fu;
        ++i;
        for (; n > 0 && i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80; --n, ++i)
            v = (v << 6) | (static_cast<unsigned char>(s[i]) & 0x3Fu);
        out += v;
    }
    return out;
}

}  // namespace

Geometry parse_text(Parser& p, const Token& kw) {
    (void)kw;
    std::string path;
    Token font_tok = p.next();
    if (font_tok.is(Kw::k_ttf)) {
        font_tok = p.peek();
        const std::string name = p.parse_string();
        path = p.find_file(name);
        // as POV-Ray's Locate_File for fonts: the name as given, else with ".ttf" added
        if (path.empty()) path = p.find_file(name + ".ttf");
        if (path.empty()) p.error(font_tok, "cannot find font file \"" + name + "\"");
    } else if (font_tok.is(Kw::k_internal)) {
        const Token at = p.peek();
        const int n = p.parse_int("the internal font number", -2147483647LL, 2147483647LL);
        const std::string name = font::internal_font_name(n);
        path = p.find_file(name);
        if (path.empty()) p.error(at, "cannot find the file of internal font " + std::to_string(n) + " (" + name + ")");
        font_tok = at;
    } else {
        p.error(font_tok, "expected ttf or internal in text");
    }
    const auto font = p.load_font(path, font_tok);
    p.optional_comma();
    const Token str_tok = p.peek();
    const std::u32string chars = characters(p.parse_string(), p.utf8_strings());
    p.optional_comma();
    const double depth = p.parse_float();
    p.optional_comma();
    const Vec3 offset = p.parse_vector3();

    std::vector<font::PlacedGlyph> placed;
    try {
        placed = font::layout(*font, chars, offset);
    } catch (const font::FontError& e) {
        p.error(font_tok, "font file \"" + path + "\": " + e.what());
    }
    for (char32_t c : chars)
        if (c != ' ' && font->glyph_index(c) == 0)
            p.warning(str_tok, "character " + std::to_string(unsigned(c)) + " is not in font \"" +
                                   fs::path(path).filename().string() + "\": drawn as the font's glyph 0, as POV-Ray does");
    Csg u;
    u.op = CsgOp::Union;
    const Transform tiny = Transform::rotate(Vec3(0.001));
    for (const auto& g : placed) {
        Object o;
        o.geometry = Glyph{g.outline, depth};
        o.transform = Transform::translate(g.offset).then(tiny);
        o.where = SourceLoc{};
        u.children.push_back(std::move(o));
    }
    return u;
}

}  // namespace pov::parse
