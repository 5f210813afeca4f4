#pragma once
// User functions as plain data (POV-Ray 3.7 `function { ... }`): an expression tree over the
// function's parameters, as the parser read it. The tracer compiles it once per scene into
// its evaluator (tracer/function/); nothing here evaluates. See docs/functions.md.
#include <memory>
#include <string>
#include <vector>

#include "scene/math.hpp"
#include "scene/spline.hpp"

namespace pov {

struct Pattern;
struct Pigment;

namespace fn {

struct Function;

// Maths built-ins of one and two arguments (POV-Ray's function language: sys1 / sys2 calls).
enum class Math1 : unsigned char {
    Sin, Cos, Tan, Asin, Acos, Atan, Sinh, Cosh, Tanh, Asinh, Acosh, Atanh, Abs, Radians, Degrees,
    Int, Floor, Ceil, Sqrt, Exp, Ln, Log10, Sqr
};
enum class Math2 : unsigned char { Pow, Atan2, Mod, Div };

enum class Op : unsigned char {
    Const,     // value
    Var,       // slot: a parameter (0..params-1) or a sum/prod variable
    Neg,
    Add, Sub, Mul, Div,
    Lt, Le, Eq, Ne, Ge, Gt,  // 1 or 0
    And, Or,                 // (a != 0) and/or (b != 0), both sides evaluated
    Call1,     // math1(args[0])
    Call2,     // math2(args[0], args[1])
    Min, Max,  // two or more arguments
    Select,    // select(a, b, c [, d])
    Sum, Prod, // slot = loop variable; args: from, to, body
    Internal,  // internal function `index` of functions.inc, args: x, y, z, parameters
    Call,      // a user function `callee` (inlined when compiled); `member` for vector ones
};

struct Node {
    Op op = Op::Const;
    double value = 0.0;
    int slot = 0;                  // Var, Sum/Prod
    int index = 0;                 // Call1/Call2: the Math1/Math2 value; Internal: its number
    int member = 0;                // Call of a vector function: component 0..4, 5 = gray
    std::vector<std::shared_ptr<const Node>> args;
    std::shared_ptr<const Function> callee;
};
using NodePtr = std::shared_ptr<const Node>;

// What a function is: an expression, one of POV-Ray's internal functions, or a vector
// function built from a pattern, a pigment, a transform or a spline (scene/spline.hpp; a
// declared SDL `spline { ... }` is held as such a function of one parameter).
enum class Kind : unsigned char { Expr, Internal, Pattern, Pigment, Transform, Spline };

struct Function {
    Kind kind = Kind::Expr;
    std::vector<std::string> params;  // x, y, z unless a parameter list was written
    int slots = 3;                    // params plus sum/prod variables
    NodePtr body;                     // Expr
    int internal = 0;                 // Internal: its number
    std::shared_ptr<const Pattern> pattern;  // Pattern (value in [0, 1], maps ignored)
    std::shared_ptr<const Pigment> pigment;  // Pigment: <r, g, b, f, t>
    Transform transform;                     // Transform: the point moved by it
    std::shared_ptr<const Spline> spline;    // Spline: its value at the one parameter
    int components() const {
        return kind == Kind::Pigment ? 5 : kind == Kind::Transform ? 3 : kind == Kind::Spline ? spline->terms : 1;
    }
    int arity() const { return int(params.size()); }
};

// Number of parameters after x, y, z that internal function `n` takes; -1 if it has none.
int internal_extra_params(int n);
// Its name in functions.inc (for messages), "" if unknown.
const char* internal_name(int n);

}  // namespace fn
}  // namespace pov
