// File I/O directives (POV-Ray 3.7 manual, "File I/O Directives"):
//   #fopen Id "name" read|write|append     #fclose Id
//   #read (Id, Var1, Var2, ...)           #write (Id, Item1, Item2, ...)
// `defined(Id)` turns false once a #read has consumed the last value (the file is then
// closed and Id undefined), which is how scenes loop over a data file.
// Writing is restricted to ParseOptions::write_dirs, as POV-Ray's [File I/O Security]
// "restricted" setting restricts it to its read+write paths.
#include <charconv>
#include <filesystem>
#include <fstream>

#include "parser/parser.hpp"

namespace pov::parse {

namespace fs = std::filesystem;

namespace {
// Is `target` (absolute, normalised) inside `dir` (absolute, normalised)?
bool inside(const fs::path& target, const fs::path& dir, bool subfolders) {
    const fs::path parent = target.parent_path();
    if (!subfolders) return parent == dir;
    const fs::path rel = parent.lexically_relative(dir);
    return !rel.empty() && *rel.begin() != "..";
}

// Absolute, with `.`/`..` and the symbolic links of the existing part resolved, so that
// neither `../` nor a link can lead a write out of a permitted folder.
fs::path resolved(const fs::path& p) {
    std::error_code ec;
    fs::path a = fs::absolute(p, ec);
    if (ec) return p.lexically_normal();
    fs::path c = fs::weakly_canonical(a, ec);
    return ec ? a.lexically_normal() : c;
}

std::string number_text(double d) {
    char buf[64];
    // The shortest text that reads back as the same double (POV-Ray writes %g, 6 digits).
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    return std::string(buf, r.ptr);
}
}  // namespace

bool Parser::may_write(const std::string& name) const {
    const fs::path target = resolved(name);
    for (const auto& d : options_.write_dirs)
        if (!d.path.empty() && inside(target, resolved(d.path), d.subfolders)) return true;
    return false;
}

// Data files are found as include files are (the including file's folder, the scene's
// folder, the library paths), then relative to the current folder, where #write puts them.
std::string Parser::find_data_file(const std::string& name, const SourceFile* from) const {
    const std::string p = find_include(name, from, false);
    if (!p.empty()) return p;
    std::error_code ec;
    return fs::is_regular_file(name, ec) ? name : std::string();
}

std::shared_ptr<FileVal> Parser::file_of(const Token& id) {
    if (id.kind != TokKind::Ident) error(id, "expected a file identifier");
    const ValuePtr v = lookup(id.text);
    if (!v) error(id, "file identifier '" + id.text + "' is not open (or not defined)");
    const auto* f = std::get_if<std::shared_ptr<FileVal>>(&v->data);
    if (!f) error(id, "'" + id.text + "' is not a file identifier (it holds " + std::string(type_name(v->data)) + ")");
    return *f;
}

void Parser::close_file(const std::string& id) {
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
        auto f = it->find(id);
        if (f == it->end()) continue;
        if (auto* fv = std::get_if<std::shared_ptr<FileVal>>(&f->second->data)) {
            if ((*fv)->out) (*fv)->out->close();
            (*fv)->out.reset();
            (*fv)->data.reset();
        }
        it->erase(f);
        return;
    }
}

void Parser::directive_fopen() {
    const Token id = raw_next();
    if (id.kind != TokKind::Ident) {
        if (id.kind == TokKind::Keyword) error(id, "'" + id.text + "' is a reserved word and cannot name a file");
        error(id, "expected a file identifier after #fopen");
    }
    const Token name_tok = peek();
    const std::string name = parse_string();
    const Token mode = next();
    if (!mode.is(Kw::k_read) && !mode.is(Kw::k_write) && !mode.is(Kw::k_append))
        error(mode, "expected read, write or append after the file name of #fopen");
    auto file = std::make_shared<FileVal>();
    if (mode.is(Kw::k_read)) {
        const SourceFile* from = sources_.empty() ? nullptr : sources_.back().file;
        const std::string path = find_data_file(name, from);
        if (path.empty()) error(name_tok, "cannot find file \"" + name + "\" to read (#fopen " + id.text + ")");
        std::string text;
        if (!read_text_file(path, text)) error(name_tok, "cannot open file \"" + path + "\" for reading");
        file->path = path;
        file->data = tokenize(path, fs::path(path).parent_path().string(), std::move(text));
    } else {
        if (!may_write(name))
            error(name_tok, "writing to \"" + resolved(name).string() +
                                "\" is not allowed: files may be written only in the scene's folder, the output "
                                "image's folder, the current folder and folders given with --allow-write=DIR");
        file->path = name;
        file->out = std::make_shared<std::ofstream>(
            name, mode.is(Kw::k_append) ? std::ios::binary | std::ios::app : std::ios::binary | std::ios::trunc);
        if (!*file->out) error(name_tok, "cannot open file \"" + name + "\" for writing");
    }
    auto v = std::make_shared<Value>();
    v->data = file;
    assign(id.text, v, false);
}

// POV-Ray 3.7 closes a file that #read reached the end of and undefines its identifier, and
// its #fclose ignores a name that is no open file (tokenize.cpp, Parse_Fclose), so the usual
// `#read` loop followed by `#fclose` is fine. A name that holds some other value is a mistake
// POV-Ray lets pass too: a warning here.
void Parser::directive_fclose() {
    const Token id = raw_next();
    if (id.kind != TokKind::Ident) error(id, "expected a file identifier");
    const ValuePtr v = lookup(id.text);
    if (!v) return;  // already closed (at the end of a #read) or never opened
    if (!std::holds_alternative<std::shared_ptr<FileVal>>(v->data)) {
        warning(id, "#fclose: '" + id.text + "' is not a file identifier (it holds " + std::string(type_name(v->data)) +
                        "); ignored, as POV-Ray does");
        return;
    }
    close_file(id.text);
}

// One value of a data file: a string, a float (optionally signed) or a vector <...> of
// 2 to 5 such floats, values separated by commas. Returns false at the end of the file.
bool Parser::read_data_value(FileVal& f, Val& out) {
    const SourceFile& d = *f.data;
    auto at = [&](std::size_t i) -> const RawToken& { return d.tokens[i < d.tokens.size() ? i : d.tokens.size() - 1]; };
    auto fail = [&](std::size_t i, const std::string& what) {
        const Token e = d.token(i < d.tokens.size() ? i : d.tokens.size() - 1);
        throw SceneError(loc_of(e), "#read: " + what, source_line_of(e));
    };
    auto signed_number = [&](const char* what) {
        double sign = 1.0;
        if (at(f.pos).kind == TokKind::Punct && (at(f.pos).op == '-' || at(f.pos).op == '+')) {
            if (at(f.pos).op == '-') sign = -1.0;
            ++f.pos;
        }
        if (at(f.pos).kind != TokKind::Number) fail(f.pos, std::string("expected ") + what);
        return sign * at(f.pos++).number;
    };
    while (at(f.pos).kind == TokKind::Punct && at(f.pos).op == ',') ++f.pos;
    const RawToken& r = at(f.pos);
    if (r.kind == TokKind::End) return false;
    if (r.kind == TokKind::String) {
        out = d.strings[r.text];
        ++f.pos;
        return true;
    }
    if (r.kind == TokKind::Punct && r.op == '<') {
        const std::size_t open = f.pos++;
        VecVal v;
        v.n = 0;
        for (;;) {
            if (v.n == 5) fail(f.pos, "a vector has at most 5 components");
            v.c[static_cast<std::size_t>(v.n++)] = signed_number("a number in the vector");
            if (at(f.pos).kind == TokKind::Punct && at(f.pos).op == ',') {
                ++f.pos;
                continue;
            }
            if (at(f.pos).kind == TokKind::Punct && at(f.pos).op == '>') break;
            fail(f.pos, "expected ',' or '>' in the vector");
        }
        ++f.pos;
        if (v.n < 2) fail(open, "a vector needs at least 2 components");
        out = v;
        return true;
    }
    out = signed_number("a float, vector or string (data files hold literals only)");
    return true;
}

void Parser::directive_read(const Token& t) {
    expect('(', "after #read");
    const Token id = raw_next();
    const std::shared_ptr<FileVal> f = file_of(id);
    if (!f->data) error(id, "file '" + id.text + "' was opened for writing, not reading");
    std::vector<Token> vars;
    // commas optional, as in #write (POV-Ray's Parse_Read)
    for (bool comma = false;;) {  // comma: the last token was one
        const Token var = raw_next();
        if (var.is(')')) break;
        if (var.is(',')) {
            if (comma) error(var, "expected an identifier to read into");
            comma = true;
            continue;
        }
        comma = false;
        if (var.kind != TokKind::Ident) {
            if (var.kind == TokKind::Keyword) error(var, "'" + var.text + "' is a reserved word and cannot be read into");
            error(var, "expected an identifier to read into");
        }
        if (peek().is('[')) error(peek(), "#read into array elements is not supported yet");
        vars.push_back(var);
    }
    if (vars.empty()) error(t, "#read needs at least one identifier to read into");
    for (const Token& var : vars) {
        Val v;
        if (!read_data_value(*f, v)) break;  // read past the end: the rest stay as they were
        auto value = std::make_shared<Value>();
        value->data = std::move(v);
        assign(var.text, value, false);  // undefined names become global, as in POV-Ray
    }
    // At the end of the data the file closes and its identifier is undefined.
    const SourceFile& d = *f->data;
    while (f->pos < d.tokens.size() && d.tokens[f->pos].kind == TokKind::Punct && d.tokens[f->pos].op == ',') ++f->pos;
    if (f->pos >= d.tokens.size() || d.tokens[f->pos].kind == TokKind::End) close_file(id.text);
}

void Parser::directive_write() {
    expect('(', "after #write");
    const Token id = raw_next();
    const std::shared_ptr<FileVal> f = file_of(id);
    if (!f->out) error(id, "file '" + id.text + "' was opened for reading, not writing");
    std::string text;
    // Commas are optional, after the file identifier and between the values, as in POV-Ray
    // (tokenize.cpp, Parse_Write: `#write(HTMLFile Header1)` in the sample portfolio/html_gen.inc).
    for (;;) {
        if (accept(')')) break;
        if (accept(',')) continue;
        const Token where = peek();
        if (where.kind == TokKind::End) error(where, "expected ')' to close #write");
        const Val v = parse_expression();
        if (const auto* s = std::get_if<std::string>(&v)) {
            text += *s;
        } else if (const auto* d = std::get_if<double>(&v)) {
            text += number_text(*d);
        } else if (const auto* vec = std::get_if<VecVal>(&v)) {
            text += '<';
            for (int i = 0; i < vec->n; ++i) {
                if (i) text += ',';
                text += number_text(vec->c[static_cast<std::size_t>(i)]);
            }
            text += '>';
        } else {
            error(where, std::string("#write takes strings, floats and vectors, not ") + type_name(v));
        }
    }
    // A directive met while reading the arguments may have closed the file (fuzzer finding:
    // `#write (Out, "a", ⏎ #fclose Out`).
    if (!f->out) error(id, "file '" + id.text + "' was closed while #write read its arguments");
    *f->out << text;
    if (!*f->out) error(id, "cannot write to \"" + f->path + "\"");
}

}  // namespace pov::parse
