// The function compiler and its register machine (program.hpp, docs/functions.md).
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>
#include <tuple>

#include "scene/pattern.hpp"
#include "scene/texture.hpp"
#include "tracer/function/program.hpp"
#include "tracer/texture/material.hpp"
#include "tracer/texture/pattern_eval.hpp"

namespace pov::fn {

namespace {
constexpr long kMaxLoop = 10000000;  // sum/prod iterations (POV-Ray has no bound; a scene cannot mean more)

double math1(Math1 f, double a) {
    switch (f) {
        case Math1::Sin: return std::sin(a);
        case Math1::Cos: return std::cos(a);
        case Math1::Tan: return std::tan(a);
        case Math1::Asin: return std::asin(a);
        case Math1::Acos: return std::acos(a);
        case Math1::Atan: return std::atan(a);
        case Math1::Sinh: return std::sinh(a);
        case Math1::Cosh: return std::cosh(a);
        case Math1::Tanh: return std::tanh(a);
        case Math1::Asinh: return std::asinh(a);
        case Math1::Acosh: return std::acosh(a);
        case Math1::Atanh: return std::atanh(a);
        case Math1::Abs: return std::abs(a);
        case Math1::Radians: return a * (kPi / 180.0);
        case Math1::Degrees: return a * (180.0 / kPi);
        case Math1::Int: return std::trunc(a);
        case Math1::Floor: return std::floor(a);
        case Math1::Ceil: return std::ceil(a);
        case Math1::Sqrt: return std::sqrt(a);
        case Math1::Exp: return std::exp(a);
        case Math1::Ln: return std::log(a);
        case Math1::Log10: return std::log10(a);
        case Math1::Sqr: return a * a;
    }
    return 0.0;
}

double math2(Math2 f, double a, double b) {
    switch (f) {
        case Math2::Pow: return std::pow(a, b);
        case Math2::Atan2: return std::atan2(a, b);
        case Math2::Mod: return std::fmod(a, b);
        case Math2::Div: return std::trunc(a / b);
    }
    return 0.0;
}
}  // namespace

Program::Program() = default;
Program::~Program() = default;

void Program::run(const Instr* begin, const Instr* end, double* r) const {
    for (const Instr* i = begin; i < end; ++i) {
        switch (i->code) {
            case Code::Mov: r[i->dst] = r[i->a]; break;
            case Code::Neg: r[i->dst] = -r[i->a]; break;
            case Code::Add: r[i->dst] = r[i->a] + r[i->b]; break;
            case Code::Sub: r[i->dst] = r[i->a] - r[i->b]; break;
            case Code::Mul: r[i->dst] = r[i->a] * r[i->b]; break;
            case Code::Div: r[i->dst] = r[i->a] / r[i->b]; break;
            case Code::Lt: r[i->dst] = r[i->a] < r[i->b] ? 1.0 : 0.0; break;
            case Code::Le: r[i->dst] = r[i->a] <= r[i->b] ? 1.0 : 0.0; break;
            case Code::Eq: r[i->dst] = r[i->a] == r[i->b] ? 1.0 : 0.0; break;
            case Code::Ne: r[i->dst] = r[i->a] != r[i->b] ? 1.0 : 0.0; break;
            case Code::Ge: r[i->dst] = r[i->a] >= r[i->b] ? 1.0 : 0.0; break;
            case Code::Gt: r[i->dst] = r[i->a] > r[i->b] ? 1.0 : 0.0; break;
            case Code::And: r[i->dst] = (r[i->a] != 0.0 && r[i->b] != 0.0) ? 1.0 : 0.0; break;
            case Code::Or: r[i->dst] = (r[i->a] != 0.0 || r[i->b] != 0.0) ? 1.0 : 0.0; break;
            case Code::Math1: r[i->dst] = math1(Math1(i->aux8), r[i->a]); break;
            case Code::Math2: r[i->dst] = math2(Math2(i->aux8), r[i->a], r[i->b]); break;
            case Code::Min: {
                double m = r[i->a];
                for (int j = 1; j < i->n; ++j) m = std::min(m, r[i->a + j]);
                r[i->dst] = m;
                break;
            }
            case Code::Max: {
                double m = r[i->a];
                for (int j = 1; j < i->n; ++j) m = std::max(m, r[i->a + j]);
                r[i->dst] = m;
                break;
            }
            case Code::Select3: r[i->dst] = r[i->a] < 0.0 ? r[i->b] : r[i->c]; break;
            case Code::Select4: {
                const double s = r[i->a];
                r[i->dst] = s < 0.0 ? r[i->b] : s == 0.0 ? r[i->c] : r[i->k];
                break;
            }
            case Code::Sum: case Code::Prod: {
                const bool sum = i->code == Code::Sum;
                double acc = sum ? 0.0 : 1.0;
                const double hi = r[i->c];
                long count = 0;
                for (double v = r[i->b]; v <= hi && count < kMaxLoop; v += 1.0, ++count) {
                    r[i->a] = v;
                    run(i + 1, i + 1 + i->n, r);
                    acc = sum ? acc + r[i->k] : acc * r[i->k];
                }
                r[i->dst] = acc;
                i += i->n;
                break;
            }
            case Code::Internal: r[i->dst] = internal_function(i->aux, r + i->a, noise_generator_); break;
            case Code::Pattern:
                r[i->dst] = (*patterns_[std::size_t(i->aux)])(Vec3(r[i->a], r[i->a + 1], r[i->a + 2]));
                break;
            case Code::Pigment: {
                const RGBFT c = pigments_[std::size_t(i->aux)]->eval(Vec3(r[i->a], r[i->a + 1], r[i->a + 2]));
                // POV-Ray 3.7 keeps colours in float: its pigment functions return float channels
                const float cr = float(c.rgb.r), cg = float(c.rgb.g), cb = float(c.rgb.b);
                double* o = r + i->dst;
                o[0] = cr;
                o[1] = cg;
                o[2] = cb;
                o[3] = float(c.filter);
                o[4] = float(c.transmit);
                o[5] = 0.297 * cr + 0.589 * cg + 0.114 * cb;  // POV-Ray's gray
                break;
            }
            case Code::Transform: {
                const Vec3 q = transforms_[std::size_t(i->aux)].point(Vec3(r[i->a], r[i->a + 1], r[i->a + 2]));
                r[i->dst] = q.x;
                r[i->dst + 1] = q.y;
                r[i->dst + 2] = q.z;
                break;
            }
            case Code::Spline: splines_[std::size_t(i->aux)]->eval(r[i->a], r + i->dst); break;
        }
    }
}

// Plain loops: a few doubles each, where a call of memcpy cost more than the copy (GCC would
// turn the loops back into that call).
#if defined(__GNUC__) && !defined(__clang__)
__attribute__((optimize("no-tree-loop-distribute-patterns")))
#endif
void Program::execute(double* regs, const double* args) const {
    const int na = arity_;
    for (int j = 0; j < na; ++j) regs[j] = args[j];
    const double* c = consts_.data();
    const int nc = int(consts_.size());
    for (int j = 0; j < nc; ++j) regs[na + j] = c[j];
    run(code_.data(), code_.data() + code_.size(), regs);
}

double Program::eval(const double* args) const {
    constexpr int kStack = 96;
    if (nregs_ <= kStack) {
        double regs[kStack];
        execute(regs, args);
        return regs[results_[0]];
    }
    std::vector<double> regs(static_cast<std::size_t>(nregs_));
    execute(regs.data(), args);
    return regs[std::size_t(results_[0])];
}

void Program::eval_vector(const double* args, double* out) const {
    std::vector<double> regs(static_cast<std::size_t>(nregs_));
    execute(regs.data(), args);
    for (std::size_t c = 0; c < results_.size(); ++c) out[c] = regs[std::size_t(results_[c])];
}

// ---- the compiler ---------------------------------------------------------------------

class Compiler {
public:
    Compiler(Program& p, const CompileOptions& o) : p_(p), opt_(o) {}

    void run(const Function& f) {
        p_.arity_ = f.arity();
        p_.noise_generator_ = opt_.noise_generator;
        std::vector<Operand> args;
        for (int i = 0; i < f.arity(); ++i) args.push_back(Operand{false, 0.0, i});
        std::vector<Operand> results;
        call(f, args, -1, results);
        std::vector<std::int32_t> res;
        for (const Operand& r : results) res.push_back(reg_of(r));
        // final register numbering: parameters, constants, temporaries
        const int nc = int(consts_.size());
        auto map = [&](std::int32_t& r) {
            if (r >= kTemp) r = p_.arity_ + nc + (r - kTemp);
            else if (r >= kConst) r = p_.arity_ + (r - kConst);
        };
        for (Instr& i : p_.code_) {
            map(i.dst);
            map(i.a);
            map(i.b);
            map(i.c);
            if (i.code == Code::Sum || i.code == Code::Prod || i.code == Code::Select4) map(i.k);
        }
        p_.consts_ = consts_;
        for (std::int32_t r : res) {
            map(r);
            p_.results_.push_back(r);
        }
        p_.nregs_ = p_.arity_ + int(consts_.size()) + temps_;
    }

private:
    static constexpr std::int32_t kConst = 1 << 24, kTemp = 1 << 28;
    struct Operand {
        bool is_const = false;
        double value = 0.0;
        std::int32_t reg = 0;
    };
    using Key = std::tuple<int, int, int, std::int32_t, std::int32_t, std::int32_t, std::int32_t, std::int32_t>;

    std::int32_t const_reg(double v) {
        for (std::size_t i = 0; i < consts_.size(); ++i)
            if (std::memcmp(&consts_[i], &v, sizeof v) == 0) return kConst + std::int32_t(i);
        consts_.push_back(v);
        return kConst + std::int32_t(consts_.size() - 1);
    }
    std::int32_t reg_of(const Operand& o) { return o.is_const ? const_reg(o.value) : o.reg; }
    std::int32_t temp(int n = 1) {
        const std::int32_t r = kTemp + temps_;
        temps_ += n;
        return r;
    }
    static Operand konst(double v) { return Operand{true, v, 0}; }

    // Emits `i` (dst filled in) unless the same computation exists already.
    Operand emit(Instr i, int width = 1) {
        const Key key{int(i.code), int(i.aux8), i.aux, i.a, i.b, i.c, i.n, i.k};
        if (opt_.fold) {
            if (auto it = cse_.find(key); it != cse_.end()) return Operand{false, 0.0, it->second};
        }
        i.dst = temp(width);
        p_.code_.push_back(i);
        if (opt_.fold) {
            cse_[key] = i.dst;
            cse_log_.push_back(key);
        }
        return Operand{false, 0.0, i.dst};
    }

    // Folds a pure instruction over constants with the evaluator itself (same results).
    double fold(Instr i, const std::vector<double>& vals) {
        Program tmp;
        tmp.noise_generator_ = opt_.noise_generator;
        std::vector<double> regs(vals);
        regs.push_back(0.0);
        i.dst = std::int32_t(vals.size());
        tmp.run(&i, &i + 1, regs.data());
        return regs.back();
    }

    Operand binary(Code c, Operand a, Operand b, std::uint8_t aux8 = 0) {
        if (opt_.fold) {
            if (a.is_const && b.is_const) {
                Instr i;
                i.code = c;
                i.aux8 = aux8;
                i.a = 0;
                i.b = 1;
                return konst(fold(i, {a.value, b.value}));
            }
            // identities that hold for every value, NaN and infinities included
            if (c == Code::Mul && b.is_const && b.value == 1.0) return a;
            if (c == Code::Mul && a.is_const && a.value == 1.0) return b;
            if (c == Code::Div && b.is_const && b.value == 1.0) return a;
            // a / 2^k is a * 2^-k to the bit (both round the same real number once)
            if (c == Code::Div && b.is_const && std::isfinite(b.value) && b.value != 0.0) {
                int e = 0;
                const double m = std::frexp(b.value, &e);
                if (std::abs(m) == 0.5 && e - 1 >= -1021 && e - 1 <= 1021)
                    return binary(Code::Mul, a, konst(std::ldexp(std::copysign(1.0, m), 1 - e)));
            }
            if (c == Code::Sub && b.is_const && b.value == 0.0 && !std::signbit(b.value)) return a;
            if (c == Code::Add && b.is_const && b.value == 0.0 && std::signbit(b.value)) return a;
        }
        Instr i;
        i.code = c;
        i.aux8 = aux8;
        i.a = reg_of(a);
        i.b = reg_of(b);
        return emit(i);
    }

    Operand unary(Code c, Operand a, std::uint8_t aux8 = 0) {
        if (opt_.fold && a.is_const) {
            Instr i;
            i.code = c;
            i.aux8 = aux8;
            i.a = 0;
            return konst(fold(i, {a.value}));
        }
        Instr i;
        i.code = c;
        i.aux8 = aux8;
        i.a = reg_of(a);
        return emit(i);
    }

    // x^n for a whole n in 1..8 by squaring (POV-Ray turns pow with a constant exponent 0..8
    // into multiplies too).
    Operand power(Operand a, int n) {
        if (n == 1) return a;
        const Operand h = power(a, n / 2);
        const Operand sq = binary(Code::Mul, h, h);
        return (n & 1) ? binary(Code::Mul, sq, a) : sq;
    }

    // Arguments into consecutive temporaries (internal functions, pattern/pigment calls, min/max).
    std::int32_t block(const std::vector<Operand>& args) {
        std::vector<std::int32_t> regs;
        for (const Operand& o : args) regs.push_back(reg_of(o));
        if (opt_.fold) {
            if (auto it = blocks_.find(regs); it != blocks_.end()) return it->second;
        }
        const std::int32_t base = temp(int(args.size()));
        if (opt_.fold) blocks_[regs] = base;
        for (std::size_t j = 0; j < args.size(); ++j) {
            Instr m;
            m.code = Code::Mov;
            m.a = reg_of(args[j]);
            m.dst = base + std::int32_t(j);
            p_.code_.push_back(m);
        }
        return base;
    }

    Operand node(const Node& n, std::vector<Operand>& slots) {
        // inlining can multiply a chain of functions that each call the last one twice
        if (++nodes_ > 2000000)
            throw std::runtime_error("function too complex (more than 2000000 operations with its calls inlined)");
        switch (n.op) {
            case Op::Const: return konst(n.value);
            case Op::Var: return slots.at(std::size_t(n.slot));
            case Op::Neg: return unary(Code::Neg, node(*n.args[0], slots));
            case Op::Add: case Op::Sub: case Op::Mul: case Op::Div: case Op::Lt: case Op::Le: case Op::Eq:
            case Op::Ne: case Op::Ge: case Op::Gt: case Op::And: case Op::Or: {
                static constexpr Code codes[] = {Code::Add, Code::Sub, Code::Mul, Code::Div, Code::Lt, Code::Le,
                                                 Code::Eq, Code::Ne, Code::Ge, Code::Gt, Code::And, Code::Or};
                const Code c = codes[int(n.op) - int(Op::Add)];
                const Operand a = node(*n.args[0], slots);
                const Operand b = node(*n.args[1], slots);
                return binary(c, a, b);
            }
            case Op::Call1: {
                const Operand a = node(*n.args[0], slots);
                if (opt_.fold && Math1(n.index) == Math1::Sqr && !a.is_const) return binary(Code::Mul, a, a);
                return unary(Code::Math1, a, std::uint8_t(n.index));
            }
            case Op::Call2: {
                const Operand a = node(*n.args[0], slots);
                const Operand b = node(*n.args[1], slots);
                if (opt_.fold && Math2(n.index) == Math2::Pow && b.is_const && !a.is_const) {
                    const double e = b.value;
                    if (e == 0.0) return konst(1.0);
                    if (e >= 1.0 && e <= 8.0 && e == std::floor(e)) return power(a, int(e));
                    if (e == 0.5) return unary(Code::Math1, a, std::uint8_t(Math1::Sqrt));
                }
                return binary(Code::Math2, a, b, std::uint8_t(n.index));
            }
            case Op::Min: case Op::Max: {
                std::vector<Operand> a;
                bool all_const = true;
                for (const auto& c : n.args) {
                    a.push_back(node(*c, slots));
                    all_const = all_const && a.back().is_const;
                }
                const bool mn = n.op == Op::Min;
                if (opt_.fold && all_const) {
                    double m = a[0].value;
                    for (std::size_t j = 1; j < a.size(); ++j) m = mn ? std::min(m, a[j].value) : std::max(m, a[j].value);
                    return konst(m);
                }
                if (a.size() == 2) {
                    Instr i;
                    i.code = mn ? Code::Min : Code::Max;
                    i.n = 2;
                    i.a = block(a);
                    return emit(i);
                }
                Instr i;
                i.code = mn ? Code::Min : Code::Max;
                i.n = int(a.size());
                i.a = block(a);
                return emit(i);
            }
            case Op::Select: {
                const Operand s = node(*n.args[0], slots);
                if (opt_.fold && s.is_const) {
                    if (n.args.size() == 3) return node(*n.args[s.value < 0.0 ? 1 : 2], slots);
                    return node(*n.args[s.value < 0.0 ? 1 : s.value == 0.0 ? 2 : 3], slots);
                }
                Instr i;
                i.a = reg_of(s);
                i.b = reg_of(node(*n.args[1], slots));
                i.c = reg_of(node(*n.args[2], slots));
                if (n.args.size() == 4) {
                    i.code = Code::Select4;
                    i.k = reg_of(node(*n.args[3], slots));
                } else {
                    i.code = Code::Select3;
                }
                return emit(i);
            }
            case Op::Sum: case Op::Prod: {
                const Operand from = node(*n.args[0], slots);
                const Operand to = node(*n.args[1], slots);
                Instr i;
                i.code = n.op == Op::Sum ? Code::Sum : Code::Prod;
                i.a = temp();
                i.b = reg_of(from);
                i.c = reg_of(to);
                const std::size_t at = p_.code_.size();
                p_.code_.push_back(i);
                const std::size_t log_mark = cse_log_.size();
                auto saved = cse_;
                auto saved_blocks = blocks_;
                if (slots.size() <= std::size_t(n.slot)) slots.resize(std::size_t(n.slot) + 1);
                const Operand saved_slot = slots[std::size_t(n.slot)];
                slots[std::size_t(n.slot)] = Operand{false, 0.0, i.a};
                Operand body = node(*n.args[2], slots);
                if (body.is_const) {
                    Instr m;
                    m.code = Code::Mov;
                    m.a = const_reg(body.value);
                    m.dst = temp();
                    p_.code_.push_back(m);
                    body = Operand{false, 0.0, m.dst};
                }
                slots[std::size_t(n.slot)] = saved_slot;
                cse_ = std::move(saved);  // values computed in the body are not valid after it
                cse_log_.resize(log_mark);
                blocks_ = std::move(saved_blocks);
                Instr& loop = p_.code_[at];
                loop.n = int(p_.code_.size() - at - 1);
                loop.k = body.reg;
                loop.dst = temp();
                return Operand{false, 0.0, loop.dst};
            }
            case Op::Internal: {
                std::vector<Operand> a;
                bool all_const = true;
                for (const auto& c : n.args) {
                    a.push_back(node(*c, slots));
                    all_const = all_const && a.back().is_const;
                }
                if (opt_.fold && all_const) {
                    std::vector<double> v;
                    for (const Operand& o : a) v.push_back(o.value);
                    return konst(internal_function(n.index, v.data(), opt_.noise_generator));
                }
                Instr i;
                i.code = Code::Internal;
                i.aux = n.index;
                i.n = int(a.size());
                i.a = block(a);
                return emit(i);
            }
            case Op::Call: {
                std::vector<Operand> a;
                for (const auto& c : n.args) a.push_back(node(*c, slots));
                std::vector<Operand> out;
                call(*n.callee, a, n.member, out);
                return out.at(0);
            }
        }
        throw std::logic_error("function compiler: unknown node");
    }

    // f(args): its components (member >= 0: only that one) appended to `out`.
    void call(const Function& f, const std::vector<Operand>& args, int member, std::vector<Operand>& out) {
        if (++depth_ > 200) throw std::runtime_error("function calls nested too deeply");
        switch (f.kind) {
            case Kind::Expr: {
                std::vector<Operand> slots(std::size_t(std::max(f.slots, f.arity())));
                for (std::size_t j = 0; j < args.size() && j < slots.size(); ++j) slots[j] = args[j];
                out.push_back(node(*f.body, slots));
                break;
            }
            case Kind::Internal: {
                Node n;
                n.op = Op::Internal;
                n.index = f.internal;
                // the arguments are already compiled: pass them through Var nodes
                std::vector<Operand> slots(args);
                for (std::size_t j = 0; j < args.size(); ++j) {
                    auto v = std::make_shared<Node>();
                    v->op = Op::Var;
                    v->slot = int(j);
                    n.args.push_back(v);
                }
                out.push_back(node(n, slots));
                break;
            }
            case Kind::Pattern: {
                Instr i;
                i.code = Code::Pattern;
                i.aux = pattern_index(f);
                i.a = block(args);
                out.push_back(emit(i));
                break;
            }
            case Kind::Pigment: {
                Instr i;
                i.code = Code::Pigment;
                i.aux = pigment_index(f);
                i.a = block(args);
                const Operand base = emit(i, 6);
                if (member >= 0) {
                    out.push_back(Operand{false, 0.0, base.reg + member});
                } else {
                    for (int c = 0; c < 5; ++c) out.push_back(Operand{false, 0.0, base.reg + c});
                }
                break;
            }
            case Kind::Transform: {
                Instr i;
                i.code = Code::Transform;
                i.aux = int(p_.transforms_.size());
                p_.transforms_.push_back(f.transform);
                i.a = block(args);
                const Operand base = emit(i, 3);
                if (member >= 0) {
                    out.push_back(Operand{false, 0.0, base.reg + std::min(member, 2)});
                } else {
                    for (int c = 0; c < 3; ++c) out.push_back(Operand{false, 0.0, base.reg + c});
                }
                break;
            }
            case Kind::Spline: {
                Instr i;
                i.code = Code::Spline;
                i.aux = spline_index(f);
                i.a = reg_of(args.at(0));
                const Operand base = emit(i, 5);
                const int terms = f.components();
                if (member >= 0) {
                    out.push_back(Operand{false, 0.0, base.reg + std::min(member, terms - 1)});
                } else {
                    for (int c = 0; c < terms; ++c) out.push_back(Operand{false, 0.0, base.reg + c});
                }
                break;
            }
        }
        --depth_;
    }

    int pattern_index(const Function& f) {
        if (auto it = pattern_ids_.find(&f); it != pattern_ids_.end()) return it->second;
        // through the pool: pigment_pattern's pigment and the waves table come with it
        if (!p_.pool_) p_.pool_ = std::make_unique<tex::TexturePool>(opt_.noise_generator);
        p_.patterns_.push_back(std::make_unique<tex::PatternEval>(p_.pool_->prepare(*f.pattern)));
        const int id = int(p_.patterns_.size()) - 1;
        pattern_ids_[&f] = id;
        return id;
    }

    int spline_index(const Function& f) {
        if (auto it = spline_ids_.find(&f); it != spline_ids_.end()) return it->second;
        p_.splines_.push_back(f.spline);
        const int id = int(p_.splines_.size()) - 1;
        spline_ids_[&f] = id;
        return id;
    }

    int pigment_index(const Function& f) {
        if (auto it = pigment_ids_.find(&f); it != pigment_ids_.end()) return it->second;
        if (!p_.pool_) p_.pool_ = std::make_unique<tex::TexturePool>(opt_.noise_generator);
        p_.pigments_.push_back(p_.pool_->pigment(*f.pigment));
        const int id = int(p_.pigments_.size()) - 1;
        pigment_ids_[&f] = id;
        return id;
    }

    Program& p_;
    const CompileOptions& opt_;
    std::vector<double> consts_;
    int temps_ = 0;
    int depth_ = 0;
    long nodes_ = 0;
    std::map<Key, std::int32_t> cse_;
    std::vector<Key> cse_log_;
    std::map<std::vector<std::int32_t>, std::int32_t> blocks_;
    std::map<const Function*, int> pattern_ids_, pigment_ids_, spline_ids_;
};

std::shared_ptr<const Program> compile(const Function& f, const CompileOptions& options) {
    auto p = std::make_shared<Program>();
    Compiler(*p, options).run(f);
    return p;
}

}  // namespace pov::fn
