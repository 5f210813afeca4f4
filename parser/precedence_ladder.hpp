#pragma once
// The one operator-precedence ladder of povtrace's parser, shared by parse-time SDL
// expressions (parser/expressions.cpp, which evaluates as it reads) and function bodies
// (parser/function_body.cpp, which builds an expression tree). Lowest level first:
//
//   ?:            (SDL only; right-associative: a ? b : c ? d : e = a ? b : (c ? d : e))
//   | &           (SDL: one level, left to right, as POV-Ray 3.7's Parse_Logical;
//                  functions: | below &, as its function parser's table)
//   < <= = != >= >   left to right: 3 > 2 > 1 is (3 > 2) > 1 = 0
//   + -           left to right
//   * /           left to right
//   unary - + (!) (SDL: any number in a row, ! included; functions: one only, no !)
//   the operand   (the builder's: primary with members, calls, array indices)
//
// docs/functions.md ("One precedence ladder") lists the corner cases, checked against
// POV-Ray 3.7 (tests/unit/parser/precedence_ladder_test.cpp).
//
// The builder B gives the ladder its values and decides what each operator makes of them:
//   using Value = ...;                      what a level returns
//   static constexpr bool kOneLogicLevel;   | and & share a level
//   Parser& parser();
//   bool relations_on();                    ?:, | & and relations are read at all
//   bool ternary_on();                      ?: is read
//   bool relation_continues(const Value& a, const Token& op);  op (one of < l = n g >) after a
//                                           is a relation (not the end of a vector, ...)
//   Value condition(const Token& q, Value c);                   ?: condition, before its branches
//   Value choose(const Token& q, Value c, Value a, Value b);    c ? a : b
//   Value logical(const Token& op, Value a, Value b);           op is | or &
//   Value relation(const Token& op, Value a, Value b);          op.op is < l = n g >
//   Value arithmetic(const Token& op, Value a, Value b);        op.op is + - * /
//   bool unary_operator(const Token& t, bool after_unary);      t starts a unary operation
//   Value unary(const Token& op, Value v);
//   Value operand();
#include <utility>

#include "parser/parser.hpp"

namespace pov::parse {

template <class B>
class PrecedenceLadder {
public:
    using Value = typename B::Value;
    explicit PrecedenceLadder(B& b) : b_(b), p_(b.parser()) {}

    Value ternary() {
        Value c = logical_or();
        if (!b_.ternary_on() || !b_.relations_on() || !p_.peek().is('?')) return c;
        const Token q = p_.next();
        c = b_.condition(q, std::move(c));
        Value a = ternary();
        p_.expect(':', "in a ?: expression");
        Value e = ternary();
        return b_.choose(q, std::move(c), std::move(a), std::move(e));
    }

    Value logical_or() {
        Value a = logical_and();
        while (b_.relations_on() && (p_.peek().is('|') || (B::kOneLogicLevel && p_.peek().is('&')))) {
            const Token op = p_.next();
            a = b_.logical(op, std::move(a), logical_and());
        }
        return a;
    }

    Value logical_and() {
        if constexpr (B::kOneLogicLevel) {
            return relation();
        } else {
            Value a = relation();
            while (b_.relations_on() && p_.peek().is('&')) {
                const Token op = p_.next();
                a = b_.logical(op, std::move(a), relation());
            }
            return a;
        }
    }

    Value relation() {
        Value a = additive();
        if (!b_.relations_on()) return a;
        for (;;) {
            const Token& t = p_.peek();
            if (t.kind != TokKind::Punct) return a;
            const char op = t.op;
            if (!(op == '<' || op == 'l' || op == '=' || op == 'n' || op == 'g' || op == '>')) return a;
            if (!b_.relation_continues(a, t)) return a;
            const Token r = p_.next();
            a = b_.relation(r, std::move(a), additive());
        }
    }

    Value additive() {
        Value a = multiplicative();
        while (p_.peek().is('+') || p_.peek().is('-')) {
            const Token op = p_.next();
            a = b_.arithmetic(op, std::move(a), multiplicative());
        }
        return a;
    }

    Value multiplicative() {
        Value a = unary(false);
        while (p_.peek().is('*') || p_.peek().is('/')) {
            const Token op = p_.next();
            a = b_.arithmetic(op, std::move(a), unary(false));
        }
        return a;
    }

    Value unary(bool after_unary) {
        if (!b_.unary_operator(p_.peek(), after_unary)) return b_.operand();
        const Token op = p_.next();
        DepthGuard guard(p_, op);
        return b_.unary(op, unary(true));
    }

private:
    B& b_;
    Parser& p_;
};

}  // namespace pov::parse
