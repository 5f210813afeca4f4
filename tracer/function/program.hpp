#pragma once
// A user function compiled once per scene into a flat register program (docs/functions.md):
// every value of the expression tree gets a register; parameters first, then constants,
// then temporaries. Constant subtrees are folded (with the same evaluator), pow() and sqr()
// with a small whole exponent become multiplies, identical subexpressions share a register,
// and user functions are inlined. Evaluation only reads the program and writes registers in
// the caller's frame, so one program runs on every render thread without locks.
#include <cstdint>
#include <memory>
#include <numbers>
#include <vector>

#include "scene/function.hpp"

namespace pov::tex {
struct PatternEval;
struct PigmentEval;
class TexturePool;
}  // namespace pov::tex

namespace pov::fn {

inline constexpr double kPi = std::numbers::pi;  // shared by compile.cpp and internal.cpp

enum class Code : std::uint8_t {
    Mov, Neg, Add, Sub, Mul, Div, Lt, Le, Eq, Ne, Ge, Gt, And, Or,
    Math1, Math2, Min, Max, Select3, Select4,
    Sum, Prod,       // loop: var register a, from b, to c; body = the next `n` instructions, result in reg k
    Internal,        // aux = number; args in registers a .. a+n-1
    Pattern,         // aux = pattern index; args a, a+1, a+2
    Pigment,         // aux = pigment index; args a..a+2; component n (5 = gray)
    Transform,       // aux = transform index; args a..a+2; component n
    Spline,          // aux = spline index; arg a; all five components from dst
};

struct Instr {
    Code code = Code::Mov;
    std::uint8_t aux8 = 0;   // Math1 / Math2 selector
    std::int32_t dst = 0, a = 0, b = 0, c = 0;
    std::int32_t n = 0, k = 0, aux = 0;
};

struct CompileOptions {
    int noise_generator = 2;  // the scene's global_settings noise_generator
    bool fold = true;         // constant folding and algebraic shortcuts (tests compare both)
};

class Program {
public:
    Program();
    ~Program();
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    // f(args) for a float function (vector functions: component 0).
    double eval(const double* args) const;
    // All components of a vector function (count = components()).
    void eval_vector(const double* args, double* out) const;
    double operator()(double x, double y, double z) const {
        const double a[3] = {x, y, z};
        return eval(a);
    }

    int arity() const { return arity_; }
    int components() const { return int(results_.size()); }
    std::size_t size() const { return code_.size(); }
    int registers() const { return nregs_; }

private:
    friend class Compiler;
    void run(const Instr* begin, const Instr* end, double* r) const;
    void execute(double* regs, const double* args) const;

    std::vector<Instr> code_;
    std::vector<double> consts_;  // registers [arity_, arity_ + consts_.size())
    std::vector<int> results_;    // register of each component
    int arity_ = 3;
    int nregs_ = 3;
    int noise_generator_ = 2;
    std::vector<std::unique_ptr<tex::PatternEval>> patterns_;
    std::unique_ptr<tex::TexturePool> pool_;
    std::vector<const tex::PigmentEval*> pigments_;
    std::vector<Transform> transforms_;
    std::vector<std::shared_ptr<const Spline>> splines_;
};

std::shared_ptr<const Program> compile(const Function& f, const CompileOptions& options = {});

// POV-Ray's internal function `n` on args (x, y, z, parameters...); noise_generator for
// f_noise3d and the noise-based ones.
double internal_function(int n, const double* args, int noise_generator);

}  // namespace pov::fn
