#pragma once
// Tokens of the scene language. Files are tokenised once (grammar/lexical.hpp) and
// the tokens are replayed by the directive layer (includes, macros, loops).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/keywords.hpp"
#include "scene/diagnostic.hpp"

namespace pov::parse {

#define POVTRACE_KW_ENUM(name) k_##name,
enum class Kw : std::uint16_t { none, POVTRACE_KEYWORDS(POVTRACE_KW_ENUM) count };
#undef POVTRACE_KW_ENUM

const char* keyword_name(Kw k);
Kw keyword_from_text(std::string_view text);  // Kw::none if not reserved (parser/keyword_table.cpp)

enum class TokKind : std::uint8_t { End, Number, String, Keyword, Ident, Directive, Punct };

struct SourceFile;
struct Value;

struct Token {
    TokKind kind = TokKind::End;
    Kw kw = Kw::none;   // Keyword and Directive
    char op = 0;        // Punct: the character; '<=' -> 'l', '>=' -> 'g', '!=' -> 'n'
    double number = 0;  // Number
    std::string text;   // Ident name, String contents (escapes decoded), keyword text
    const SourceFile* file = nullptr;
    int line = 0, column = 0;
    // Filled when an identifier is fetched: the value it names at that moment
    // (POV-Ray resolves identifiers as tokens are read, which macros rely on).
    std::shared_ptr<Value> sym;

    bool is(char c) const { return kind == TokKind::Punct && op == c; }
    bool is(Kw k) const { return kind == TokKind::Keyword && kw == k; }
};

// The compact stored form of a token (24 bytes: big Blender meshes have millions).
struct RawToken {
    double number = 0;
    std::uint32_t text = 0;  // index into SourceFile::strings (identifiers, strings)
    int line = 0, column = 0;
    Kw kw = Kw::none;
    TokKind kind = TokKind::End;
    char op = 0;
};

// One tokenised file (or string), kept alive for the whole parse so that macro
// bodies and error messages can refer into it.
struct SourceFile {
    std::string name;  // as shown in messages
    std::string dir;   // folder, for #include search ("" = current)
    std::string text;
    std::vector<std::size_t> line_starts;
    std::vector<RawToken> tokens;      // ends with an End token
    std::vector<std::string> strings;  // [0] = ""

    std::string line_text(int line) const;
    Token token(std::size_t index) const;  // the full token at `index`
};

// Reads a whole file into `out` with one allocation (a stringstream copies a big scene
// several times); false if it cannot be opened or read.
bool read_text_file(const std::string& path, std::string& out);

// Asks the kernel to back [p, p + bytes) with transparent huge pages where it can (a hint;
// no effect where THP is off). Big arrays the parser fills once (tokens, objects) otherwise
// take one page fault per 4 KB: 16 000 for the tokens of 10^5 spheres.
void advise_huge_pages(const void* p, std::size_t bytes);

// Tokenises `text`; throws SceneError with the location of a lexical error.
std::shared_ptr<SourceFile> tokenize(std::string name, std::string dir, std::string text);

SourceLoc loc_of(const Token& t);
std::string source_line_of(const Token& t);

}  // namespace pov::parse
