// Directives, executed by the token layer when a `#` token is fetched:
// #declare #local #undef #if #ifdef #ifndef #elseif #else #switch #case #range #break
// #while #for #macro #include #version #default #debug #warning #error
// (#fopen #fclose #read #write: file_io.cpp).
#include <cmath>
#include <filesystem>
#include <fstream>

#include "parser/parser.hpp"

namespace pov::parse {

namespace fs = std::filesystem;

namespace {
bool opens_block(Kw k) {
    return k == Kw::k_if || k == Kw::k_ifdef || k == Kw::k_ifndef || k == Kw::k_switch || k == Kw::k_while ||
           k == Kw::k_for || k == Kw::k_macro;
}
}  // namespace

// Skips tokens (without executing anything) up to the #end matching the current
// level, or, at that level, an #else / #elseif (stop_at_else) or #case / #range /
// #break (stop_at_case). The stopping directive is consumed.
Parser::SkipStop Parser::skip_until(bool stop_at_else, bool stop_at_case, Token* stop_token) {
    int depth = 0;
    const std::size_t level = sources_.size();
    for (;;) {
        if (pending_.empty() && (sources_.size() < level || sources_.empty() ||
                                 sources_.back().pos >= sources_.back().end ||
                                 sources_.back().file->tokens[sources_.back().pos].kind == TokKind::End)) {
            const Cond* c = conds_.empty() ? nullptr : &conds_.back();
            Token here;
            here.file = last_file_;
            here.line = last_line_;
            here.column = last_column_;
            error(c ? c->where : here, "missing #end");
        }
        Token t = raw_next();
        if (t.kind != TokKind::Directive) continue;
        if (opens_block(t.kw)) {
            ++depth;
            continue;
        }
        if (t.kw == Kw::k_end) {
            if (depth == 0) {
                if (stop_token) *stop_token = t;
                return SkipStop::End;
            }
            --depth;
            continue;
        }
        if (depth != 0) continue;
        if (stop_at_else && t.kw == Kw::k_else) return SkipStop::Else;
        if (stop_at_else && t.kw == Kw::k_elseif) return SkipStop::ElseIf;
        if (stop_at_case && (t.kw == Kw::k_case || t.kw == Kw::k_range || t.kw == Kw::k_else)) {
            if (stop_token) *stop_token = t;
            return t.kw == Kw::k_case ? SkipStop::Case : t.kw == Kw::k_range ? SkipStop::Range : SkipStop::Else;
        }
    }
}

void Parser::process_directive(const Token& t) {
    BarrierScope barrier(*this, true);
    if (t.kw != Kw::k_end) note_growing(t);
    switch (t.kw) {
        case Kw::k_declare: directive_declare(t, false); break;
        case Kw::k_local: directive_declare(t, true); break;
        case Kw::k_undef: {
            Token name = raw_next();
            if (name.kind != TokKind::Ident) error(name, "expected an identifier after #undef");
            for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it)
                if (it->erase(name.text)) break;
            break;
        }
        case Kw::k_if:
        case Kw::k_ifdef:
        case Kw::k_ifndef: directive_if(t, t.kw); break;
        case Kw::k_elseif:
        case Kw::k_else: {
            if (conds_.empty() || (conds_.back().kind != CondKind::If && conds_.back().kind != CondKind::Switch))
                error(t, "#" + t.text + " without #if");
            if (conds_.back().kind == CondKind::Switch) break;  // #else after a taken #case: fall through
            // the taken branch ends here: skip the rest up to #end
            skip_until(false, false, nullptr);
            conds_.pop_back();
            break;
        }
        case Kw::k_end: directive_end(t); break;
        case Kw::k_while: {
            if (sources_.empty()) error(t, "#while outside a file");
            directive_while(t, sources_.size() - 1, sources_.back().pos);
            break;
        }
        case Kw::k_for: directive_for(t); break;
        case Kw::k_switch: directive_switch(t); break;
        case Kw::k_case:
        case Kw::k_range: {
            if (conds_.empty() || conds_.back().kind != CondKind::Switch) error(t, "#" + t.text + " without #switch");
            // inside a taken case without #break: POV-Ray falls through
            expect('(', "after #case/#range");
            RelationsScope rel(*this, true);  // a parenthesised list, as POV-Ray's Parse_Float_Param
            parse_float();
            if (t.kw == Kw::k_range) {
                optional_comma();
                parse_float();
            }
            expect(')', "closing #case/#range");
            break;
        }
        case Kw::k_break: {
            // leave the innermost switch or loop, closing any #if inside it
            for (;;) {
                if (conds_.empty()) error(t, "#break outside #switch or loop");
                const CondKind k = conds_.back().kind;
                skip_until(false, false, nullptr);
                conds_.pop_back();
                if (k != CondKind::If) break;
            }
            break;
        }
        case Kw::k_macro: directive_macro(t); break;
        case Kw::k_include: directive_include(t); break;
        case Kw::k_version: {
            const Token& n = peek();
            if (n.is(Kw::k_version)) {
                next();
            } else {
                scene_.version = parse_float();
            }
            seen_version_ = true;
            accept(';');
            break;
        }
        case Kw::k_default: directive_default(); break;
        case Kw::k_debug: message(parse_string()); break;
        case Kw::k_warning: message(format_diagnostic(loc_of(t), "warning", parse_string(), source_line_of(t))); break;
        case Kw::k_error: error(t, parse_string());
        case Kw::k_fopen: directive_fopen(); break;
        case Kw::k_fclose: directive_fclose(); break;
        case Kw::k_read: directive_read(t); break;
        case Kw::k_write: directive_write(); break;
        case Kw::k_statistics:
        case Kw::k_render: parse_string(); break;
        default: unsupported_stop(t, "#" + t.text);
    }
}

void Parser::directive_declare(const Token& t, bool local) {
    const std::size_t depth = scopes_.size();
    Token name = raw_next();
    std::string deprecated;
    bool once = false;
    if (name.is(Kw::k_deprecated)) {
        name = raw_next();
        if (name.is(Kw::k_once)) {
            once = true;
            name = raw_next();
        }
        if (name.kind != TokKind::String) error(name, "expected the deprecation message string");
        deprecated = name.text;
        name = raw_next();
    }
    if (name.kind != TokKind::Ident) {
        if (name.kind == TokKind::Keyword)
            error(name, "'" + name.text + "' is a reserved word and cannot be declared");
        error(name, "expected an identifier after #" + t.text);
    }
    // element assignment: #declare A[i][j] = value
    std::vector<int> index;
    while (peek().is('[')) {
        next();
        index.push_back(parse_int("an array index", 0, 2147483647));
        expect(']', "after an array index");
    }
    expect('=', ("after '#" + t.text + " " + name.text + "'").c_str());
    // A value from a macro (`#local M = Matrix_Trans(...)`, whose body is a transform block, or
    // `Q;` before its #end) ends while that macro's scope is still open: the name is bound in the
    // scopes open at the directive (`depth`), as POV-Ray 3.7 chooses them before the value.
    Val v = parse_rvalue();
    if (auto* arr = std::get_if<std::shared_ptr<ArrayVal>>(&v)) {
        // arrays copy, element by element: an element may be changed in place later
        // (assignment through a macro parameter passed by reference)
        auto copy = std::make_shared<ArrayVal>(**arr);
        for (auto& item : copy->items)
            if (item) item = std::make_shared<Value>(*item);
        *arr = copy;
    }
    if (!index.empty()) {
        ValuePtr target = lookup(name.text);
        if (!target || !std::holds_alternative<std::shared_ptr<ArrayVal>>(target->data))
            error(name, "'" + name.text + "' is not an array");
        auto& a = *std::get<std::shared_ptr<ArrayVal>>(target->data);
        if (index.size() != a.dims.size()) error(name, "wrong number of indices for array '" + name.text + "'");
        std::size_t flat = 0;
        for (std::size_t i = 0; i < index.size(); ++i) {
            if (index[i] < 0 || index[i] >= a.dims[i])
                error(name, "array index " + std::to_string(index[i]) + " out of range for '" + name.text + "'");
            flat = flat * static_cast<std::size_t>(a.dims[i]) + static_cast<std::size_t>(index[i]);
        }
        if (a.items[flat]) {  // in place: a macro parameter may refer to this element
            a.items[flat]->data = std::move(v);
        } else {
            auto cell = std::make_shared<Value>();
            cell->data = std::move(v);
            a.items[flat] = cell;
        }
    } else {
        auto val = std::make_shared<Value>();
        val->data = std::move(v);
        val->deprecated = deprecated;
        val->deprecated_once = once;
        assign(name.text, val, local, depth);
    }
    // Only after the assignment: looking ahead may run the next directive.
    accept(';');
}

void Parser::directive_if(const Token& t, Kw kind) {
    bool cond = false;
    if (kind == Kw::k_if) {
        cond = parse_float() != 0.0;
    } else {
        expect('(', ("after #" + t.text).c_str());
        Token name = raw_next();
        if (name.kind == TokKind::Keyword) {
            cond = false;
        } else {
            if (name.kind != TokKind::Ident) error(name, "expected an identifier in #" + t.text);
            ValuePtr v = lookup(name.text);
            cond = v != nullptr;
            while (peek().is('[')) {
                next();
                const int i = parse_int("an array index", 0, 2147483647);
                expect(']', "after an array index");
                if (v) {
                    auto* a = std::get_if<std::shared_ptr<ArrayVal>>(&v->data);
                    if (!a || (*a)->dims.size() != 1 || i < 0 || i >= (*a)->dims[0]) {
                        v = nullptr;
                    } else {
                        v = (*a)->items[static_cast<std::size_t>(i)];
                    }
                }
                cond = v != nullptr;
            }
        }
        expect(')', ("closing #" + t.text).c_str());
        if (kind == Kw::k_ifndef) cond = !cond;
    }
    for (;;) {
        if (cond) {
            Cond c;
            c.kind = CondKind::If;
            c.where = t;
            conds_.push_back(c);
            return;
        }
        switch (skip_until(true, false, nullptr)) {
            case SkipStop::Else: cond = true; break;
            case SkipStop::ElseIf: cond = parse_float() != 0.0; break;
            default: return;  // #end
        }
    }
}

void Parser::directive_while(const Token& t, std::size_t source, std::size_t pos) {
    note_growing(t);
    const bool cond = parse_float() != 0.0;
    if (!cond) {
        skip_until(false, false, nullptr);
        return;
    }
    Cond c;
    c.kind = CondKind::While;
    c.source = source;
    c.pos = pos;
    c.where = t;
    conds_.push_back(c);
}

void Parser::directive_for(const Token& t) {
    expect('(', "after #for");
    Token var = raw_next();
    if (var.kind != TokKind::Ident) error(var, "expected the loop variable of #for");
    expect(',', "after the #for variable");
    const double start = parse_float();
    expect(',', "after the #for start value");
    const double end = parse_float();
    double step = 1.0;
    if (accept(',')) step = parse_float();
    expect(')', "closing #for");
    if (step == 0.0) error(t, "#for step must not be 0");
    auto v = std::make_shared<Value>();
    v->data = start;
    assign(var.text, v, false);
    if (step > 0 ? start > end : start < end) {
        skip_until(false, false, nullptr);
        return;
    }
    Cond c;
    c.kind = CondKind::For;
    c.source = sources_.size() - 1;
    c.pos = sources_.back().pos;
    c.var = var.text;
    c.end = end;
    c.step = step;
    c.where = t;
    conds_.push_back(c);
}

bool Parser::switch_matches(const Token& t, Kw kind, double value) {
    expect('(', ("after #" + t.text).c_str());
    RelationsScope rel(*this, true);  // a parenthesised list, as POV-Ray's Parse_Float_Param(2)
    bool match;
    const double a = parse_float();
    if (kind == Kw::k_range) {
        optional_comma();
        const double b = parse_float();
        match = value >= a && value <= b;
    } else {
        match = std::abs(value - a) < 1e-10 * std::max(1.0, std::abs(a));
    }
    expect(')', ("closing #" + t.text).c_str());
    return match;
}

void Parser::directive_switch(const Token& t) {
    const double value = parse_float();
    Token stop;
    for (;;) {
        const SkipStop s = skip_until(false, true, &stop);
        if (s == SkipStop::End) return;
        if (s == SkipStop::Else || switch_matches(stop, stop.kw, value)) break;
    }
    Cond c;
    c.kind = CondKind::Switch;
    c.where = t;
    conds_.push_back(c);
}

void Parser::directive_end(const Token& t) {
    if (conds_.empty()) error(t, "#end without a matching #if, #while, #for, #switch or #macro");
    Cond c = conds_.back();
    conds_.pop_back();
    if (c.kind == CondKind::While || c.kind == CondKind::For) {
        if (sources_.size() != c.source + 1) error(t, "#end of a loop in a different file or macro than its start");
        if (c.kind == CondKind::While) {
            sources_.back().pos = c.pos;
            directive_while(c.where, c.source, c.pos);
            return;
        }
        ValuePtr v = lookup(c.var);
        const double* cur = v ? std::get_if<double>(&v->data) : nullptr;
        if (!cur) error(t, "#for loop variable '" + c.var + "' is no longer a float");
        const double n = *cur + c.step;
        auto nv = std::make_shared<Value>();
        nv->data = n;
        assign(c.var, nv, false);
        if (c.step > 0 ? n <= c.end : n >= c.end) {
            sources_.back().pos = c.pos;
            conds_.push_back(c);
        }
    }
}

void Parser::directive_macro(const Token& t) {
    auto def = std::make_shared<MacroDef>();
    Token name = raw_next();
    if (name.kind != TokKind::Ident) error(name, "expected the macro name after #macro");
    def->name = name.text;
    def->where = loc_of(name);
    Token open = raw_next();
    if (!open.is('(')) error(open, "expected '(' after the macro name");
    Token p = raw_next();
    if (!p.is(')')) {
        for (;;) {
            bool opt = false;
            if (p.is(Kw::k_optional)) {
                opt = true;
                p = raw_next();
            }
            if (p.kind != TokKind::Ident) error(p, "expected a parameter name in #macro " + def->name);
            def->params.push_back(p.text);
            def->optional.push_back(opt);
            Token sep = raw_next();
            if (sep.is(')')) break;
            if (!sep.is(',')) error(sep, "expected ',' or ')' in the parameters of #macro " + def->name);
            p = raw_next();
        }
    }
    if (!pending_.empty() || sources_.empty()) error(t, "#macro in an unexpected place");
    def->file = sources_.back().file;
    def->begin = sources_.back().pos;
    Token end_tok;
    Cond guard;
    guard.where = t;
    conds_.push_back(guard);  // so a missing #end names this #macro
    skip_until(false, false, &end_tok);
    conds_.pop_back();
    def->end = sources_.back().pos - 1;
    auto v = std::make_shared<Value>();
    v->data = std::shared_ptr<const MacroDef>(def);
    assign(def->name, v, false);
}

std::string Parser::find_include(const std::string& name, const SourceFile* from, bool with_inc) const {
    std::vector<std::string> dirs;
    if (fs::path(name).is_absolute()) dirs.push_back("");
    if (from) dirs.push_back(from->dir);
    if (!sources_.empty() && sources_.front().file) dirs.push_back(sources_.front().file->dir);
    for (const auto& d : options_.library_paths) dirs.push_back(d);
    if (options_.use_default_library)
        for (const auto& d : default_library_paths()) dirs.push_back(d);
    for (const std::string& cand : {name, name + ".inc"}) {
        if (!with_inc && cand != name) break;
        for (const auto& d : dirs) {
            const fs::path p = d.empty() ? fs::path(cand) : fs::path(d) / cand;
            std::error_code ec;
            if (fs::is_regular_file(p, ec)) return p.string();
        }
    }
    return {};
}

std::string Parser::find_file(const std::string& name) const {
    return find_include(name, sources_.empty() ? nullptr : sources_.back().file, false);
}

void Parser::directive_include(const Token& t) {
    const std::string name = parse_string();
    const SourceFile* from = sources_.empty() ? nullptr : sources_.back().file;
    const std::string path = find_include(name, from);
    if (path.empty()) error(t, "cannot find include file \"" + name + "\"");
    std::shared_ptr<SourceFile> file;
    auto it = files_.find(path);
    if (it != files_.end()) {
        file = it->second;
    } else {
        std::string text;
        if (!read_text_file(path, text)) error(t, "cannot open include file \"" + path + "\"");
        file = tokenize(path, fs::path(path).parent_path().string(), std::move(text));
        files_[path] = file;
    }
    if (sources_.size() >= 1000) error(t, "include files nested too deeply");
    scopes_.emplace_back();
    Source s;
    s.file = file.get();
    s.pos = 0;
    s.end = file->tokens.size();
    s.cond_depth = conds_.size();
    s.opened_by = t;
    // Tokens already looked ahead belong after the included file.
    std::deque<Pending> saved;
    saved.swap(pending_);
    sources_.push_back(s);
    if (!saved.empty()) {
        // Cannot happen with the string forms #include accepts; keep order if it does.
        for (auto& p : saved) pending_.push_back(std::move(p));
    }
}

void Parser::directive_default() {
    expect('{', "after #default");
    BarrierScope blocks(*this, false);
    auto tex = std::make_shared<Texture>(*default_texture_);
    for (;;) {
        Token k = next();
        if (k.is('}')) break;
        if (k.is(Kw::k_texture)) {
            auto nt = parse_texture_block();
            tex = std::make_shared<Texture>(*nt);
        } else if (k.is(Kw::k_pigment)) {
            tex->layers.front().pigment = parse_pigment_block(*tex->layers.front().pigment);
        } else if (k.is(Kw::k_finish)) {
            tex->layers.front().finish = parse_finish_block(*tex->layers.front().finish);
        } else if (k.is(Kw::k_normal)) {
            tex->layers.front().normal = parse_normal_block(tex->layers.front().normal.get());
        } else {
            error(k, "expected texture, pigment, finish or normal in #default");
        }
    }
    default_texture_ = tex;
}

}  // namespace pov::parse
