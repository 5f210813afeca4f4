// The token layer: a stack of token sources (the main file, included files, macro
// bodies) with directives and macro calls executed as tokens are fetched.
#include <algorithm>
#include <cmath>
#include <iostream>

#include "parser/parser.hpp"

namespace pov::parse {

namespace {
constexpr std::size_t kMaxSourceDepth = 1000;  // include/macro nesting (also bounds recursion)
}

Parser::Parser(const ParseOptions& options) : options_(options) {
    scopes_.emplace_back();
    auto tex = std::make_shared<Texture>();
    TextureLayer layer;
    auto pig = std::make_shared<Pigment>();
    pig->color = RGBFT(RGB(0.0));
    layer.pigment = pig;
    layer.finish = std::make_shared<Finish>();
    tex->layers.push_back(layer);
    default_texture_ = tex;
}

void Parser::error(const Token& t, const std::string& msg) const {
    throw SceneError(loc_of(t), msg, source_line_of(t));
}

void Parser::unsupported(const UnsupportedFeature& u) const {
    if (!options_.unsupported_sink) throw SceneError(u.where, u.message(), u.source_line);
    options_.unsupported_sink(u);
}

void Parser::unsupported(const Token& t, const std::string& feature, const std::string& detail) const {
    unsupported(UnsupportedFeature{feature, loc_of(t), source_line_of(t), detail});
}

void Parser::unsupported_stop(const Token& t, const std::string& feature) const {
    const UnsupportedFeature u{feature, loc_of(t), source_line_of(t), {}};
    unsupported(u);
    throw CheckStopped(u.where, u.message(), u.source_line);
}

void Parser::message(const std::string& text) {
    if (options_.message_sink)
        options_.message_sink(text);
    else
        std::cerr << text << (text.empty() || text.back() != '\n' ? "\n" : "") << std::flush;
}

void Parser::warning(const Token& t, const std::string& msg) {
    message(format_diagnostic(loc_of(t), "warning", msg, source_line_of(t)));
}

void Parser::warning_once(const std::string& key, const Token& t, const std::string& msg) {
    if (warned_[key]) return;
    warned_[key] = true;
    warning(t, msg);
}

// ---- symbol tables -----------------------------------------------------------------

ValuePtr Parser::lookup(const std::string& name) const {
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
        const auto f = it->find(name);
        if (f != it->end()) return f->second;
    }
    return nullptr;
}

// #local: the innermost table. #declare: the innermost table that already holds the
// name, else the global one. A name that exists is changed in place, not replaced: a macro
// parameter passed by reference is the caller's own Value (see invoke_macro), so assigning
// to the parameter changes the caller's identifier, as in POV-Ray 3.7 (where the table entry
// of such a parameter points at the caller's entry: source/backend/parser/parse.cpp,
// Parse_RValue, and tokenize.cpp, Read_Symbol).
void Parser::assign(const std::string& name, ValuePtr v, bool local, std::size_t depth) {
    depth = std::min(depth, scopes_.size());
    const auto store = [&](ValuePtr& slot) {
        if (!slot) {
            slot = std::move(v);
            return;
        }
        slot->data = std::move(v->data);
        slot->deprecated = std::move(v->deprecated);
        slot->deprecated_once = v->deprecated_once;
        slot->deprecated_warned = false;
    };
    if (local) {
        store(scopes_[depth - 1][name]);
        return;
    }
    for (std::size_t i = depth; i-- > 0;) {
        auto f = scopes_[i].find(name);
        if (f != scopes_[i].end()) {
            store(f->second);
            return;
        }
    }
    store(scopes_.front()[name]);
}

// ---- raw token access --------------------------------------------------------------

Token Parser::source_next() {
    for (;;) {
        if (sources_.empty()) {
            Token end;
            end.file = last_file_;
            end.line = last_line_;
            end.column = last_column_;
            return end;
        }
        Source& s = sources_.back();
        if (s.pos < s.end) {
            const RawToken& r = s.file->tokens[s.pos];
            if (r.kind != TokKind::End) {
                if (options_.max_tokens != 0 && ++tokens_fetched_ > options_.max_tokens) {
                    const Token t = s.file->token(s.pos);
                    error(t, "the scene needs more than " + std::to_string(options_.max_tokens) +
                                 " tokens to run (the limit set for this parse; an endless loop?)");
                }
                last_file_ = s.file;
                last_line_ = r.line;
                last_column_ = r.column;
                return s.file->token(s.pos++);
            }
        }
        leave_source();
    }
}

void Parser::leave_source() {
    Source& s = sources_.back();
    if (conds_.size() > s.cond_depth) {
        const Cond& c = conds_.back();
        error(c.where, std::string("missing #end for this #") + keyword_name(c.where.kw) +
                           (s.is_macro ? " before the end of the macro" : " before the end of the file"));
    }
    const bool pop_scope = sources_.size() > 1;  // the main file shares the global table
    sources_.pop_back();
    if (pop_scope && scopes_.size() > 1) scopes_.pop_back();
}

Token Parser::raw_next() {
    if (!pending_.empty()) {
        Token t = std::move(pending_.front().tok);
        pending_.pop_front();
        return t;
    }
    return source_next();
}

void Parser::resolve(Token& t) {
    t.sym = lookup(t.text);
    if (t.sym && !t.sym->deprecated.empty() && !(t.sym->deprecated_once && t.sym->deprecated_warned)) {
        t.sym->deprecated_warned = true;
        warning(t, "identifier '" + t.text + "' is deprecated: " + t.sym->deprecated);
    }
}

Token Parser::next() {
    for (;;) {
        Token t;
        if (!pending_.empty()) {
            Pending p = std::move(pending_.front());
            pending_.pop_front();
            if (p.processed) {
                if (p.tok.kind == TokKind::Ident) index_array(p.tok);
                return p.tok;
            }
            t = std::move(p.tok);
        } else {
            t = source_next();
        }
        if (t.kind == TokKind::Directive) {
            process_directive(t);
            continue;
        }
        if (t.kind == TokKind::Ident) {
            resolve(t);
            if (t.sym && std::holds_alternative<std::shared_ptr<const MacroDef>>(t.sym->data)) {
                invoke_macro(t);
                continue;
            }
            index_array(t);
        }
        return t;
    }
}

// `A[i][j]` anywhere an identifier may stand: the token then names the element.
void Parser::index_array(Token& t) {
    if (!t.sym || !std::holds_alternative<std::shared_ptr<ArrayVal>>(t.sym->data) || !peek().is('[')) return;
    const auto arr = std::get<std::shared_ptr<ArrayVal>>(t.sym->data);
    std::size_t flat = 0;
    for (std::size_t d = 0; d < arr->dims.size(); ++d) {
        const Token open = expect('[', "for the next array index");
        const int i = parse_int("an array index", 0, 2147483647);
        expect(']', "after an array index");
        if (i < 0 || i >= arr->dims[d])
            error(open, "array index " + std::to_string(i) + " out of range (size " + std::to_string(arr->dims[d]) + ")");
        flat = flat * static_cast<std::size_t>(arr->dims[d]) + static_cast<std::size_t>(i);
    }
    if (!arr->items[flat]) error(t, "array element " + t.text + "[...] is not initialised");
    t.sym = arr->items[flat];
}

const Token& Parser::peek() {
    if (!pending_.empty()) {
        if (barrier_ || pending_.front().processed) return pending_.front().tok;
        Token t = next();
        unget(std::move(t));
        return pending_.front().tok;
    }
    if (!barrier_) {
        Token t = next();
        unget(std::move(t));
        return pending_.front().tok;
    }
    Token t = source_next();
    bool processed = true;
    if (t.kind == TokKind::Directive) {
        processed = false;
    } else if (t.kind == TokKind::Ident) {
        resolve(t);
        if (t.sym && std::holds_alternative<std::shared_ptr<const MacroDef>>(t.sym->data)) processed = false;
    }
    pending_.push_front(Pending{std::move(t), processed});
    return pending_.front().tok;
}

void Parser::unget(Token t) { pending_.push_front(Pending{std::move(t), true}); }

bool Parser::accept(char op) {
    const Token& t = peek();
    if (!t.is(op)) return false;
    next();
    return true;
}

bool Parser::accept(Kw k) {
    const Token& t = peek();
    if (!t.is(k)) return false;
    next();
    return true;
}

namespace {
std::string describe(const Token& t) {
    switch (t.kind) {
        case TokKind::End: return "end of file";
        case TokKind::Number: return "number";
        case TokKind::String: return "string \"" + t.text + "\"";
        case TokKind::Keyword: return "'" + t.text + "'";
        case TokKind::Ident: return "identifier '" + t.text + "'";
        case TokKind::Directive: return "#" + t.text;
        case TokKind::Punct: {
            if (t.op == 'l') return "'<='";
            if (t.op == 'g') return "'>='";
            if (t.op == 'n') return "'!='";
            return std::string("'") + t.op + "'";
        }
    }
    return "token";
}
}  // namespace

Token Parser::expect(char op, const char* context) {
    Token t = next();
    if (!t.is(op)) {
        std::string want(1, op);
        error(t, "expected '" + want + "' " + context + ", found " + describe(t));
    }
    return t;
}

Token Parser::expect(Kw k, const char* context) {
    Token t = next();
    if (!t.is(k)) error(t, std::string("expected '") + keyword_name(k) + "' " + context + ", found " + describe(t));
    return t;
}

// ---- macros ------------------------------------------------------------------------

// One argument of a macro call. POV-Ray 3.7 passes an argument that is a lone identifier by
// reference: the parameter then names the caller's identifier (or array element), and
// `#declare`/`#local` of the parameter inside the macro change it. Anything longer (an
// expression, `V.x`, a block) is evaluated and passed by value. An identifier not defined at
// the call is an error there (source/backend/parser/parse.cpp, Parse_RValue with ParFlag).
// Functions are copied, as POV-Ray does.
ValuePtr Parser::parse_macro_argument(const Token& macro) {
    Token first = next();
    if (first.kind == TokKind::Ident && !first.sym)
        error(first, "cannot pass the undefined identifier '" + first.text + "' to macro '" + macro.text +
                         "' (identifiers are passed by reference; declare it first)");
    if (first.kind == TokKind::Ident && first.sym &&
        !std::holds_alternative<std::shared_ptr<const UnsupportedVal>>(first.sym->data)) {
        const Token& after = peek();
        if (after.is(',') || after.is(')')) return first.sym;
    }
    unget(std::move(first));
    auto v = std::make_shared<Value>();
    v->data = parse_rvalue();
    return v;
}

void Parser::invoke_macro(const Token& name) {
    const auto def = std::get<std::shared_ptr<const MacroDef>>(name.sym->data);
    Token open = next();
    if (!open.is('(')) error(open, "expected '(' after macro name '" + name.text + "'");
    std::vector<std::shared_ptr<Value>> args;
    std::size_t index = 0;
    if (!accept(')')) {
        for (;;) {
            DepthGuard guard(*this, name);
            const Token& p = peek();
            if (p.is(',') || p.is(')')) {  // an omitted optional argument
                args.push_back(nullptr);
            } else {
                args.push_back(parse_macro_argument(name));
            }
            ++index;
            Token sep = next();
            if (sep.is(')')) break;
            if (sep.is(',')) continue;
            // POV-Ray's comma between macro arguments is optional (parser_tokenizer.cpp,
            // Invoke_Macro: Parse_Comma): `M(Obj -y, 0)` passes Obj and -y.
            if (index >= def->params.size())
                error(sep, "expected ')' after the arguments of macro '" + name.text + "'");
            unget(std::move(sep));
        }
    }
    if (args.size() > def->params.size())
        error(name, "macro '" + name.text + "' takes " + std::to_string(def->params.size()) + " parameters, " +
                        std::to_string(args.size()) + " given");
    std::unordered_map<std::string, ValuePtr> scope;
    for (std::size_t i = 0; i < def->params.size(); ++i) {
        if (i < args.size() && args[i]) {
            scope[def->params[i]] = args[i];
        } else if (!def->optional[i]) {
            error(name, "missing argument '" + def->params[i] + "' in call of macro '" + name.text + "'");
        }
    }
    if (sources_.size() >= kMaxSourceDepth)
        error(name, "macro calls and includes nested too deeply (more than " + std::to_string(kMaxSourceDepth) +
                        " levels; endless recursion?)");
    scopes_.push_back(std::move(scope));
    Source s;
    s.file = def->file;
    s.pos = def->begin;
    s.end = def->end;
    s.is_macro = true;
    s.cond_depth = conds_.size();
    s.opened_by = name;
    sources_.push_back(s);
}

}  // namespace pov::parse
