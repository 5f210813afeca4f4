// SDL splines: `spline { [S] [linear_spline | quadratic_spline | cubic_spline | natural_spline]
// t, value [,] ... }` after the keyword, and a call S(t [, spline type]). A spline is held as a
// vector function of one parameter (fn::Kind::Spline), so the same value serves `S(t)` in SDL
// and `function { spline { ... } }` in functions. See docs/functions.md ("Splines").
#include "parser/parser.hpp"

namespace pov::parse {

namespace {

bool spline_kind(const Token& t, Spline::Kind& k) {
    if (t.kind != TokKind::Keyword) return false;
    switch (t.kw) {
        case Kw::k_linear_spline: k = Spline::Kind::Linear; return true;
        case Kw::k_quadratic_spline: k = Spline::Kind::Quadratic; return true;
        case Kw::k_cubic_spline: k = Spline::Kind::Cubic; return true;
        case Kw::k_natural_spline: k = Spline::Kind::Natural; return true;
        default: return false;
    }
}

}  // namespace

const Spline* spline_of(const Val& v) {
    if (const auto* f = std::get_if<std::shared_ptr<const FunctionVal>>(&v))
        if ((*f)->fn && (*f)->fn->kind == fn::Kind::Spline) return (*f)->fn->spline.get();
    return nullptr;
}

std::shared_ptr<const FunctionVal> Parser::parse_spline_block(const Token& kw) {
    const Token open = expect('{', "to start the spline");
    BarrierScope blocks(*this, false);
    auto s = std::make_shared<Spline>();
    bool any = false;
    // an identifier of a spline first: a copy to change or extend
    if (const Token& p = peek(); p.kind == TokKind::Ident && p.sym) {
        if (const Spline* base = spline_of(p.sym->data)) {
            next();
            *s = *base;
            any = !s->entries.empty();
        }
    }
    for (Spline::Kind k; spline_kind(peek(), k);) {
        next();
        s->kind = k;
    }
    while (!peek().is('}')) {
        const Token at = peek();
        if (at.kind == TokKind::End) error(open, "the spline is not closed by '}'");
        const double t = parse_float();
        optional_comma();
        const Token vat = peek();
        const Val v = parse_expression();
        std::array<double, 5> c{0, 0, 0, 0, 0};
        int terms = 2;
        if (const double* d = std::get_if<double>(&v)) {
            c.fill(*d);  // a float entry counts as a 2-vector of that float
        } else if (const VecVal* vv = std::get_if<VecVal>(&v)) {
            const int n = vv->n == 0 ? 5 : vv->n;
            for (int i = 0; i < n && i < 5; ++i) c[std::size_t(i)] = vv->c[std::size_t(i)];
            terms = std::max(2, n);
        } else {
            error(vat, std::string("expected a float or vector as the spline's value, found ") + with_article(type_name(v)));
        }
        optional_comma();
        s->terms = std::max(s->terms, terms);
        s->insert(t, c);
        any = true;
    }
    next();  // '}'
    if (!any) error(kw, "a spline must have at least one entry");
    s->prepare();
    auto f = std::make_shared<fn::Function>();
    f->kind = fn::Kind::Spline;
    f->params = {"t"};
    f->slots = 1;
    f->spline = s;
    auto out = std::make_shared<FunctionVal>();
    out->fn = f;
    out->where = loc_of(kw);
    return out;
}

// S(t) gives the spline's `terms` components; S(t, linear_spline) and the other types evaluate a
// copy of the spline with that type.
Val Parser::call_spline(const Spline& s, const Token& name) {
    expect('(', "to call the spline");
    double t = 0;
    {
        RelationsScope rel(*this, true);
        t = parse_float();
    }
    const Spline* use = &s;
    Spline other;
    if (accept(',')) {
        const Token k = next();
        Spline::Kind kind;
        if (!spline_kind(k, kind))
            error(k, "expected linear_spline, quadratic_spline, cubic_spline or natural_spline after the spline's parameter");
        other = s;
        other.kind = kind;
        other.prepare();
        use = &other;
    }
    expect(')', ("to close the call of '" + name.text + "'").c_str());
    double c[5];
    use->eval(t, c);
    VecVal v;
    v.n = use->terms;
    for (int i = 0; i < v.n; ++i) v.c[std::size_t(i)] = c[i];
    return v;
}

}  // namespace pov::parse
