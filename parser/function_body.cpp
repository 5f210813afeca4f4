// `function { ... }`: POV-Ray 3.7's function language read into an expression tree
// (scene/function.hpp), and SDL calls F(...) evaluated at parse time by the compiled program.
// POV-Ray 3.7 parser/fnsyntax.cpp; what povtrace reproduces is in docs/functions.md.
//
// Operators are read by the precedence ladder shared with SDL expressions
// (parser/precedence_ladder.hpp); this file's BodyParser is its tree-building operand builder.
#include <cmath>
#include <stdexcept>

#include "parser/parser.hpp"
#include "parser/precedence_ladder.hpp"

namespace pov::parse {

namespace {
constexpr int kMaxParams = 56;  // POV-Ray's MAX_FUNCTION_PARAMETER_LIST

using fn::Node;
using fn::NodePtr;
using fn::Op;

NodePtr make(Op op, std::vector<NodePtr> args = {}) {
    auto n = std::make_shared<Node>();
    n->op = op;
    n->args = std::move(args);
    return n;
}
NodePtr constant(double v) {
    auto n = std::make_shared<Node>();
    n->op = Op::Const;
    n->value = v;
    return n;
}
NodePtr var(int slot) {
    auto n = std::make_shared<Node>();
    n->op = Op::Var;
    n->slot = slot;
    return n;
}

bool math1_of(Kw k, fn::Math1& out) {
    using M = fn::Math1;
    switch (k) {
        case Kw::k_sin: out = M::Sin; return true;
        case Kw::k_cos: out = M::Cos; return true;
        case Kw::k_tan: out = M::Tan; return true;
        case Kw::k_asin: out = M::Asin; return true;
        case Kw::k_acos: out = M::Acos; return true;
        case Kw::k_atan: out = M::Atan; return true;
        case Kw::k_sinh: out = M::Sinh; return true;
        case Kw::k_cosh: out = M::Cosh; return true;
        case Kw::k_tanh: out = M::Tanh; return true;
        case Kw::k_asinh: out = M::Asinh; return true;
        case Kw::k_acosh: out = M::Acosh; return true;
        case Kw::k_atanh: out = M::Atanh; return true;
        case Kw::k_abs: out = M::Abs; return true;
        case Kw::k_radians: out = M::Radians; return true;
        case Kw::k_degrees: out = M::Degrees; return true;
        case Kw::k_int: out = M::Int; return true;
        case Kw::k_floor: out = M::Floor; return true;
        case Kw::k_ceil: out = M::Ceil; return true;
        case Kw::k_sqrt: out = M::Sqrt; return true;
        case Kw::k_exp: out = M::Exp; return true;
        case Kw::k_ln: out = M::Ln; return true;
        case Kw::k_log: out = M::Log10; return true;
        case Kw::k_sqr: out = M::Sqr; return true;
        default: return false;
    }
}

bool math2_of(Kw k, fn::Math2& out) {
    using M = fn::Math2;
    switch (k) {
        case Kw::k_pow: out = M::Pow; return true;
        case Kw::k_atan2: out = M::Atan2; return true;
        case Kw::k_mod: out = M::Mod; return true;
        case Kw::k_div: out = M::Div; return true;
        default: return false;
    }
}

// The member after a vector function's call: component 0..4, 5 = gray; -1 if none fits.
int member_index(const Token& t, int components) {
    if (t.kind != TokKind::Keyword) return -1;
    int i = -1;
    switch (t.kw) {
        case Kw::k_x: case Kw::k_u: case Kw::k_red: i = 0; break;
        case Kw::k_y: case Kw::k_v: case Kw::k_green: i = 1; break;
        case Kw::k_z: case Kw::k_blue: i = 2; break;
        case Kw::k_t: case Kw::k_filter: i = 3; break;
        case Kw::k_transmit: i = 4; break;
        case Kw::k_gray: case Kw::k_grey: i = components == 5 ? 5 : -1; break;
        default: break;
    }
    return i < components || i == 5 ? i : -1;
}

class BodyParser {
public:
    BodyParser(Parser& p, fn::Function& f) : p_(p), f_(f) {}

    NodePtr expression() {
        DepthGuard guard(p_, p_.peek());
        return PrecedenceLadder<BodyParser>(*this).ternary();
    }

    // The function language's operand builder of the shared precedence ladder
    // (parser/precedence_ladder.hpp): each operator becomes a node of the tree.
    using Value = NodePtr;
    static constexpr bool kOneLogicLevel = false;  // | below &, as POV-Ray's function parser
    Parser& parser() { return p_; }
    bool relations_on() const { return true; }
    bool ternary_on() const { return false; }  // no ?: in functions
    bool relation_continues(const NodePtr&, const Token&) const { return true; }
    NodePtr condition(const Token&, NodePtr c) { return c; }
    NodePtr choose(const Token& q, NodePtr, NodePtr, NodePtr) {
        p_.error(q, "'?' is not an operator of the function language");
    }
    NodePtr logical(const Token& op, NodePtr a, NodePtr b) {
        return make(op.op == '|' ? Op::Or : Op::And, {std::move(a), std::move(b)});
    }
    NodePtr relation(const Token& t, NodePtr a, NodePtr b) {
        Op op = Op::Lt;
        switch (t.op) {
            case '<': op = Op::Lt; break;
            case 'l': op = Op::Le; break;
            case '=': op = Op::Eq; break;
            case 'n': op = Op::Ne; break;
            case 'g': op = Op::Ge; break;
            case '>': op = Op::Gt; break;
        }
        return make(op, {std::move(a), std::move(b)});
    }
    NodePtr arithmetic(const Token& t, NodePtr a, NodePtr b) {
        const Op op = t.op == '+' ? Op::Add : t.op == '-' ? Op::Sub : t.op == '*' ? Op::Mul : Op::Div;
        return make(op, {std::move(a), std::move(b)});
    }
    bool unary_operator(const Token& t, bool after_unary) const {
        if (t.is('!')) p_.error(t, "'!' is not an operator of the function language");
        const bool sign = t.is('-') || t.is('+');
        // POV-Ray's function parser wants an operand after a sign: `- -x` is its error too
        if (sign && after_unary) p_.error(t, "expected an operand after '-' or '+' in a function, found '" + std::string(1, t.op) + "'");
        return sign;
    }
    NodePtr unary(const Token& op, NodePtr v) { return op.op == '-' ? make(Op::Neg, {std::move(v)}) : v; }
    NodePtr operand() { return parse_primary(); }

private:
    std::vector<NodePtr> arguments(const Token& name) {
        p_.expect('(', ("after " + name.text).c_str());
        std::vector<NodePtr> args;
        if (p_.accept(')')) return args;
        for (;;) {
            args.push_back(expression());
            if (p_.accept(')')) return args;
            p_.expect(',', "between function arguments");
        }
    }

    int param_slot(const std::string& name) const {
        for (auto it = locals_.rbegin(); it != locals_.rend(); ++it)
            if (it->first == name) return it->second;
        for (std::size_t i = 0; i < f_.params.size(); ++i)
            if (f_.params[i] == name) return int(i);
        return -1;
    }

    NodePtr call(const Token& name, const std::shared_ptr<const FunctionVal>& fv) {
        if (!fv->unsupported.empty()) p_.unsupported(name, fv->unsupported, " (in '" + name.text + "')");
        std::vector<NodePtr> args = arguments(name);
        const fn::Function& callee = *fv->fn;
        if (int(args.size()) != callee.arity())
            p_.error(name, "function '" + name.text + "' takes " + std::to_string(callee.arity()) + " parameter" +
                               (callee.arity() == 1 ? "" : "s") + ", not " + std::to_string(args.size()));
        auto n = std::make_shared<Node>();
        n->op = Op::Call;
        n->callee = fv->fn;
        n->args = std::move(args);
        if (callee.components() > 1) {
            if (!p_.peek().is('.'))
                p_.error(p_.peek(), "'" + name.text + "' is a " +
                                        (callee.kind == fn::Kind::Pigment ? "pigment" : "vector") +
                                        " function: a member (.x, .red, .gray, ...) must follow its call");
            p_.next();
            const Token m = p_.next();
            const int i = member_index(m, callee.components());
            if (i < 0) p_.error(m, "'" + name.text + "' has no member '." + m.text + "'");
            n->member = i;
        }
        return n;
    }

    NodePtr loop(const Token& kw, bool sum) {
        p_.expect('(', ("after " + kw.text).c_str());
        const Token var_tok = p_.next();
        if (var_tok.kind != TokKind::Ident) p_.error(var_tok, "expected the name of the " + kw.text + " variable");
        p_.expect(',', ("after the " + kw.text + " variable").c_str());
        NodePtr from = expression();
        p_.expect(',', ("in " + kw.text + "()").c_str());
        NodePtr to = expression();
        p_.expect(',', ("in " + kw.text + "()").c_str());
        const int slot = f_.slots++;
        locals_.emplace_back(var_tok.text, slot);
        NodePtr body = expression();
        locals_.pop_back();
        p_.expect(')', ("to close " + kw.text + "()").c_str());
        auto n = std::make_shared<Node>();
        n->op = sum ? Op::Sum : Op::Prod;
        n->slot = slot;
        n->args = {from, to, body};
        return n;
    }

    NodePtr parse_primary() {
        const Token t = p_.next();
        switch (t.kind) {
            case TokKind::Number: return constant(t.number);
            case TokKind::Punct:
                if (t.op == '(') {
                    DepthGuard guard(p_, t);
                    NodePtr v = expression();
                    p_.expect(')', "to close '('");
                    return v;
                }
                break;
            case TokKind::Ident: {
                if (const int s = param_slot(t.text); s >= 0) return var(s);
                if ((t.text == "sum" || t.text == "prod") && p_.peek().is('(') &&
                    !(t.sym && std::holds_alternative<std::shared_ptr<const FunctionVal>>(t.sym->data)))
                    return loop(t, t.text == "sum");
                if (!t.sym) p_.error(t, "undefined identifier '" + t.text + "' in a function");
                const Val& v = t.sym->data;
                if (const double* d = std::get_if<double>(&v)) return constant(*d);
                if (const auto* fv = std::get_if<std::shared_ptr<const FunctionVal>>(&v)) return call(t, *fv);
                if (const VecVal* vv = std::get_if<VecVal>(&v)) {
                    if (p_.peek().is('.')) {  // a declared vector's component is a constant
                        p_.next();
                        const Token m = p_.next();
                        const int i = member_index(m, vv->n == 0 ? 5 : std::max(vv->n, vv->color ? 5 : vv->n));
                        if (i < 0 || i == 5) p_.error(m, "the vector '" + t.text + "' has no member '." + m.text + "'");
                        return constant(vv->c[std::size_t(i)]);
                    }
                }
                p_.error(t, "'" + t.text + "' is " + with_article(type_name(v)) +
                                ": a function can only use floats, parameters and functions");
            }
            case TokKind::Keyword: {
                if (const int s = param_slot(t.text); s >= 0) return var(s);
                if (f_.params.size() >= 2 && f_.params[0] == "x" && f_.params[1] == "y") {
                    if (t.is(Kw::k_u)) return var(0);  // u and v are x and y (POV-Ray)
                    if (t.is(Kw::k_v)) return var(1);
                }
                fn::Math1 m1;
                fn::Math2 m2;
                if (math1_of(t.kw, m1)) {
                    auto args = arguments(t);
                    if (args.size() != 1) p_.error(t, t.text + " takes 1 argument, not " + std::to_string(args.size()));
                    auto n = make(Op::Call1, std::move(args));
                    std::const_pointer_cast<Node>(n)->index = int(m1);
                    return n;
                }
                if (math2_of(t.kw, m2)) {
                    auto args = arguments(t);
                    if (args.size() != 2) p_.error(t, t.text + " takes 2 arguments, not " + std::to_string(args.size()));
                    auto n = make(Op::Call2, std::move(args));
                    std::const_pointer_cast<Node>(n)->index = int(m2);
                    return n;
                }
                switch (t.kw) {
                    case Kw::k_min: case Kw::k_max: {
                        auto args = arguments(t);
                        if (args.size() < 2) p_.error(t, t.text + " takes at least 2 arguments");
                        return make(t.is(Kw::k_min) ? Op::Min : Op::Max, std::move(args));
                    }
                    case Kw::k_select: {
                        auto args = arguments(t);
                        if (args.size() != 3 && args.size() != 4)
                            p_.error(t, "select takes 3 or 4 arguments, not " + std::to_string(args.size()));
                        return make(Op::Select, std::move(args));
                    }
                    case Kw::k_pi: return constant(3.14159265358979323846);
                    case Kw::k_tau: return constant(2.0 * 3.14159265358979323846);
                    case Kw::k_true: case Kw::k_yes: case Kw::k_on: return constant(1.0);
                    case Kw::k_false: case Kw::k_no: case Kw::k_off: return constant(0.0);
                    case Kw::k_clock: case Kw::k_clock_delta: case Kw::k_clock_on: case Kw::k_image_width:
                    case Kw::k_image_height: case Kw::k_version: case Kw::k_frame_number: case Kw::k_initial_clock:
                    case Kw::k_final_clock: case Kw::k_initial_frame: case Kw::k_final_frame: {
                        // SDL constants: their value now
                        p_.unget(t);
                        const Val v = p_.primary_value();
                        return constant(std::get<double>(v));
                    }
                    case Kw::k_x: case Kw::k_y: case Kw::k_z: case Kw::k_u: case Kw::k_v: case Kw::k_t:
                        p_.error(t, "'" + t.text + "' is not a parameter of this function");
                    default: break;
                }
                p_.error(t, "'" + t.text + "' cannot be used in a function");
            }
            default: break;
        }
        if (t.kind == TokKind::End) p_.error(t, "unexpected end of file in a function");
        p_.error(t, "expected an expression in the function, found '" +
                        (t.kind == TokKind::Punct ? std::string(1, t.op) : t.text) + "'");
    }

    Parser& p_;
    fn::Function& f_;
    std::vector<std::pair<std::string, int>> locals_;  // sum/prod variables in scope
};
}  // namespace

std::shared_ptr<const FunctionVal> Parser::parse_function(const Token& kw) {
    auto f = std::make_shared<fn::Function>();
    auto out = std::make_shared<FunctionVal>();
    out->where = loc_of(kw);
    bool param_list = false;
    if (peek().is('(')) {
        param_list = true;
        next();
        if (!peek().is(')')) {
            for (;;) {
                const Token n = next();
                if (n.kind != TokKind::Ident && n.kind != TokKind::Keyword) error(n, "expected a parameter name");
                for (const auto& existing : f->params)
                    if (existing == n.text) error(n, "parameter '" + n.text + "' is listed twice");
                f->params.push_back(n.text);
                if (f->params.size() > std::size_t(kMaxParams))
                    error(n, "a function has at most " + std::to_string(kMaxParams) + " parameters");
                if (accept(')')) break;
                expect(',', "between function parameters");
            }
        } else {
            next();
        }
    } else {
        f->params = {"x", "y", "z"};
    }
    f->slots = int(f->params.size());
    const Token open = expect('{', "to start the function body");
    BarrierScope blocks(*this, false);
    const Token& first = peek();
    auto no_params = [&](const char* what) {
        if (param_list) error(first, std::string("a ") + what + " function takes no parameter list");
    };
    if (first.is(Kw::k_internal)) {
        const Token ik = next();
        expect('(', "after internal");
        const Token at = peek();
        const int n = parse_int("internal function number", 0, 1000000);
        expect(')', "after the internal function number");
        const int extra = fn::internal_extra_params(n);
        if (extra < 0) error(at, "internal(" + std::to_string(n) + "): no such internal function");
        f->kind = fn::Kind::Internal;
        f->internal = n;
        f->params = {"x", "y", "z"};
        for (int i = 0; i < extra; ++i) f->params.push_back("P" + std::to_string(i));
        f->slots = int(f->params.size());
        (void)ik;
    } else if (first.is(Kw::k_pattern)) {
        no_params("pattern");
        next();
        auto pig = parse_pigment_block(Pigment{});
        f->kind = fn::Kind::Pattern;
        f->pattern = std::make_shared<const Pattern>(pig->pattern);
        if (!pig->unsupported.empty()) out->unsupported = pig->unsupported;
    } else if (first.is(Kw::k_pigment)) {
        no_params("pigment");
        next();
        auto pig = parse_pigment_block(*default_layer().pigment);
        f->kind = fn::Kind::Pigment;
        f->pigment = pig;
        if (!pig->unsupported.empty()) out->unsupported = pig->unsupported;
    } else if (first.is(Kw::k_transform)) {
        no_params("transform");
        const Token tk = next();
        f->kind = fn::Kind::Transform;
        if (peek().is('{')) {
            f->transform = parse_transform_block();
        } else {
            Transform tr;
            parse_transform_item(tk, tr);
            f->transform = tr;
        }
    } else if (first.is(Kw::k_spline)) {
        no_params("spline");
        const Token sk = next();
        f->kind = fn::Kind::Spline;
        f->spline = parse_spline_block(sk)->fn->spline;
        f->params = {"t"};
        f->slots = 1;
    } else {
        BodyParser body(*this, *f);
        f->body = body.expression();
    }
    const Token close = next();
    if (!close.is('}')) error(close, "expected '}' to close the function body (opened at line " +
                                         std::to_string(open.line) + ")");
    if (f->kind != fn::Kind::Expr && f->kind != fn::Kind::Internal && f->kind != fn::Kind::Spline) {
        f->params = {"x", "y", "z"};
        f->slots = 3;
    }
    out->fn = f;
    return out;
}

Val Parser::call_function(const FunctionVal& fv, const Token& name) {
    if (fv.fn && fv.fn->kind == fn::Kind::Spline) return call_spline(*fv.fn->spline, name);
    expect('(', "to call the function");
    std::vector<double> args;
    {
        RelationsScope rel(*this, true);
        if (!accept(')')) {
            for (;;) {
                args.push_back(parse_float());
                if (accept(')')) break;
                expect(',', "between function arguments");
            }
        }
    }
    if (!fv.unsupported.empty()) {
        unsupported(name, fv.unsupported, " (in '" + name.text + "')");
        return 0.0;
    }
    const fn::Function& f = *fv.fn;
    if (int(args.size()) != f.arity())
        error(name, "function '" + name.text + "' takes " + std::to_string(f.arity()) + " parameter" +
                        (f.arity() == 1 ? "" : "s") + ", not " + std::to_string(args.size()));
    if (!fv.program) {
        fn::CompileOptions o;
        o.noise_generator = scene_.settings.noise_generator;
        try {
            fv.program = fn::compile(f, o);
        } catch (const std::runtime_error& e) {
            error(name, e.what());
        }
    }
    if (f.components() == 1) return fv.program->eval(args.data());
    double c[5] = {0, 0, 0, 0, 0};
    fv.program->eval_vector(args.data(), c);
    VecVal v;
    v.n = f.components();
    v.color = f.kind == fn::Kind::Pigment;
    for (int i = 0; i < v.n; ++i) v.c[std::size_t(i)] = c[i];
    return v;
}

}  // namespace pov::parse
