// Runs the PEGTL lexical grammar over a file and collects tokens.
#include <sys/mman.h>

#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <fstream>

#include "grammar/lexical.hpp"
#include "parser/token.hpp"

namespace pov::parse {

namespace {
bool is_directive_word(Kw k) {
    switch (k) {
        case Kw::k_declare: case Kw::k_local: case Kw::k_undef: case Kw::k_if: case Kw::k_ifdef:
        case Kw::k_ifndef: case Kw::k_elseif: case Kw::k_else: case Kw::k_end: case Kw::k_switch:
        case Kw::k_case: case Kw::k_range: case Kw::k_break: case Kw::k_while: case Kw::k_for:
        case Kw::k_macro: case Kw::k_include: case Kw::k_version: case Kw::k_default: case Kw::k_debug:
        case Kw::k_warning: case Kw::k_error: case Kw::k_fopen: case Kw::k_fclose: case Kw::k_read:
        case Kw::k_write: case Kw::k_statistics: case Kw::k_render:
            return true;
        default:
            return false;
    }
}

struct LexState {
    SourceFile* file;
};

template <typename Input>
RawToken make_token(const Input& in, TokKind kind) {
    RawToken t;
    t.kind = kind;
    // the iterator, not position(): position() copies the source name every time
    const auto& it = in.iterator();
    t.line = static_cast<int>(it.line);
    t.column = static_cast<int>(it.column);
    return t;
}

std::string decode_escapes(const std::string& raw) {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] != '\\' || i + 1 >= raw.size()) {
            out += raw[i];
            continue;
        }
        const char c = raw[++i];
        switch (c) {
            case 'n': out += '\n'; break;
            case 't': out += '\t'; break;
            case 'r': out += '\r'; break;
            case 'a': out += '\a'; break;
            case 'b': out += '\b'; break;
            case 'f': out += '\f'; break;
            case 'v': out += '\v'; break;
            case '0': out += '\0'; break;
            default: out += c; break;  // \\ \" \' and anything else: the character itself
        }
    }
    return out;
}

template <typename Rule>
struct action : tao::pegtl::nothing<Rule> {};

template <>
struct action<grammar::number> {
    template <typename Input>
    static void apply(const Input& in, LexState& st) {
        RawToken t = make_token(in, TokKind::Number);
        const auto r = std::from_chars(in.begin(), in.end(), t.number);  // exactly the matched text
        if (r.ec == std::errc::result_out_of_range) {
            // 1e400 does not fit a double; 1e-400 underflows. POV-Ray would silently use inf/0.
            Token e;
            e.file = st.file;
            e.line = t.line;
            e.column = t.column;
            throw SceneError(loc_of(e), "number " + in.string() + " is out of range", source_line_of(e));
        }
        st.file->tokens.push_back(std::move(t));
    }
};

template <>
struct action<grammar::string_literal> {
    template <typename Input>
    static void apply(const Input& in, LexState& st) {
        RawToken t = make_token(in, TokKind::String);
        const std::string s = in.string();
        t.text = static_cast<std::uint32_t>(st.file->strings.size());
        st.file->strings.push_back(decode_escapes(s.substr(1, s.size() - 2)));
        st.file->tokens.push_back(std::move(t));
    }
};

// A word is a keyword if the table says so, else an identifier.
template <>
struct action<grammar::word> {
    template <typename Input>
    static void apply(const Input& in, LexState& st) {
        const std::string_view w(in.begin(), in.size());
        const Kw kw = keyword_from_text(w);
        RawToken t = make_token(in, kw == Kw::none ? TokKind::Ident : TokKind::Keyword);
        if (kw != Kw::none) {
            t.kw = kw;
        } else {
            t.text = static_cast<std::uint32_t>(st.file->strings.size());
            st.file->strings.emplace_back(w);
        }
        st.file->tokens.push_back(t);
    }
};

template <>
struct action<grammar::directive> {
    template <typename Input>
    static void apply(const Input& in, LexState& st) {
        RawToken t = make_token(in, TokKind::Directive);
        std::string s = in.string();
        std::size_t p = 1;
        while (p < s.size() && (s[p] == ' ' || s[p] == '\t')) ++p;
        const std::string word = s.substr(p);
        t.kw = keyword_from_text(word);
        if (!is_directive_word(t.kw)) {
            Token e;
            e.file = st.file;
            e.line = t.line;
            e.column = t.column;
            throw SceneError(loc_of(e), "unknown directive '#" + word + "'", source_line_of(e));
        }
        st.file->tokens.push_back(std::move(t));
    }
};

template <>
struct action<grammar::punctuation> {
    template <typename Input>
    static void apply(const Input& in, LexState& st) {
        RawToken t = make_token(in, TokKind::Punct);
        const std::string s = in.string();
        t.op = s[0];
        if (s.size() == 2) t.op = s[0] == '<' ? 'l' : s[0] == '>' ? 'g' : 'n';
        st.file->tokens.push_back(std::move(t));
    }
};

}  // namespace

void advise_huge_pages(const void* p, std::size_t bytes) {
    constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
    const auto b = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t first = (b + kHuge - 1) & ~(kHuge - 1), last = (b + bytes) & ~(kHuge - 1);
    if (last > first) (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

bool read_text_file(const std::string& path, std::string& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) return false;
    in.seekg(0, std::ios::beg);
    out.assign(static_cast<std::size_t>(size), '\0');
    in.read(out.data(), size);
    out.resize(static_cast<std::size_t>(in.gcount()));
    return !in.bad();
}

std::string SourceFile::line_text(int line) const {
    if (line < 1 || static_cast<std::size_t>(line) > line_starts.size()) return {};
    const std::size_t b = line_starts[static_cast<std::size_t>(line - 1)];
    std::size_t e = text.find('\n', b);
    if (e == std::string::npos) e = text.size();
    if (e > b && text[e - 1] == '\r') --e;
    return text.substr(b, e - b);
}

Token SourceFile::token(std::size_t index) const {
    const RawToken& r = tokens[index];
    Token t;
    t.kind = r.kind;
    t.kw = r.kw;
    t.op = r.op;
    t.number = r.number;
    t.file = this;
    t.line = r.line;
    t.column = r.column;
    if (r.kind == TokKind::Ident || r.kind == TokKind::String) t.text = strings[r.text];
    else if (r.kind == TokKind::Keyword || r.kind == TokKind::Directive) t.text = keyword_name(r.kw);
    return t;
}

SourceLoc loc_of(const Token& t) {
    return SourceLoc{t.file ? t.file->name : std::string(), t.line, t.column};
}

std::string source_line_of(const Token& t) { return t.file ? t.file->line_text(t.line) : std::string(); }

std::shared_ptr<SourceFile> tokenize(std::string name, std::string dir, std::string text) {
    auto file = std::make_shared<SourceFile>();
    file->name = std::move(name);
    file->dir = std::move(dir);
    file->text = std::move(text);
    // Dense data ("1,2,3,") has a token every 2 characters. Reserving that much costs only
    // address space (untouched pages are never faulted in) and spares big files a
    // reallocation that copies every token (mesh2 data has one per ~2.8 characters).
    file->tokens.reserve(file->text.size() / 2 + 16);
    advise_huge_pages(file->tokens.data(), file->tokens.capacity() * sizeof(RawToken));
    file->strings.emplace_back();
    file->line_starts.push_back(0);
    for (std::size_t i = 0; i < file->text.size(); ++i)
        if (file->text[i] == '\n') file->line_starts.push_back(i + 1);
    LexState st{file.get()};
    tao::pegtl::memory_input<> in(file->text.data(), file->text.size(), file->name);
    try {
        tao::pegtl::parse<grammar::file, action, grammar::control>(in, st);
    } catch (const tao::pegtl::parse_error& e) {
        const auto& pos = e.positions().front();
        Token t;
        t.file = file.get();
        t.line = static_cast<int>(pos.line);
        t.column = static_cast<int>(pos.column);
        std::string msg(e.message());
        if (msg == "unexpected character" && pos.byte < file->text.size()) {
            const unsigned char c = static_cast<unsigned char>(file->text[pos.byte]);
            msg += c >= 32 && c < 127 ? std::string(" '") + static_cast<char>(c) + "'" : " (byte " + std::to_string(c) + ")";
        }
        throw SceneError(loc_of(t), msg, source_line_of(t));
    }
    RawToken end;
    end.kind = TokKind::End;
    end.line = static_cast<int>(file->line_starts.size());
    end.column = static_cast<int>(file->text.size() - file->line_starts.back()) + 1;
    file->tokens.push_back(std::move(end));
    return file;
}

}  // namespace pov::parse
