// julia_fractal: POV-Ray 3.7's quaternion and hypercomplex Julia sets (its iteration, distance
// estimates and normals as docs/shapes.md describes them), with every crossing of the bounding
// sphere's chord collected so that CSG sees the whole line; gaps are classified by the same
// orbit test as inside().
#include <algorithm>
#include <cmath>
#include <vector>

#include "scene/object.hpp"
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

namespace {

constexpr double kTol = 1e-8;  // POV-Ray's Fractal_Tolerance

struct Q {
    double x = 0, y = 0, z = 0, w = 0;
};
struct Cx {
    double x = 0, y = 0;
};

Q at(const double* s, int i) { return Q{s[4 * i], s[4 * i + 1], s[4 * i + 2], s[4 * i + 3]}; }
void put(double* s, int i, const Q& q) {
    s[4 * i] = q.x;
    s[4 * i + 1] = q.y;
    s[4 * i + 2] = q.z;
    s[4 * i + 3] = q.w;
}
double norm2(const Q& q) { return q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w; }

// ---- the commutative hypercomplex algebra and its functions ------------------------------

Q hmul(const Q& a, const Q& b) {
    return Q{a.x * b.x - a.y * b.y - a.z * b.z + a.w * b.w, a.y * b.x + a.x * b.y - a.w * b.z - a.z * b.w,
             a.z * b.x - a.w * b.y + a.x * b.z - a.y * b.w, a.w * b.x + a.z * b.y + a.y * b.z + a.x * b.w};
}
Q hsqr(const Q& a) {
    return Q{a.x * a.x - a.y * a.y - a.z * a.z + a.w * a.w, 2.0 * (a.x * a.y - a.z * a.w),
             2.0 * (a.z * a.x - a.w * a.y), 2.0 * (a.w * a.x + a.z * a.y)};
}
Q hreciprocal(const Q& a) {
    const double det = ((a.x - a.w) * (a.x - a.w) + (a.y + a.z) * (a.y + a.z)) *
                       ((a.x + a.w) * (a.x + a.w) + (a.y - a.z) * (a.y - a.z));
    if (det == 0.0) return Q{};
    const double mod = norm2(a), k = a.x * a.w - a.y * a.z;
    return Q{(a.x * mod - 2.0 * a.w * k) / det, (-a.y * mod - 2.0 * a.z * k) / det,
             (-a.z * mod - 2.0 * a.y * k) / det, (a.w * mod - 2.0 * a.x * k) / det};
}

Cx cmul(Cx a, Cx b) { return Cx{a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x}; }
Cx cdiv(Cx a, Cx b) {
    const double m = b.x * b.x + b.y * b.y;
    if (m == 0.0) return Cx{};
    const double bx = b.x / m, by = -b.y / m;
    return Cx{a.x * bx - a.y * by, a.x * by + a.y * bx};
}
Cx cln(Cx a) { return Cx{std::log(std::sqrt(a.x * a.x + a.y * a.y)), std::atan2(a.y, a.x)}; }
Cx csqrt(Cx a) {
    if (a.x == 0.0 && a.y == 0.0) return Cx{};
    const double mag = std::sqrt(std::sqrt(a.x * a.x + a.y * a.y)), th = std::atan2(a.y, a.x) / 2.0;
    return Cx{mag * std::cos(th), mag * std::sin(th)};
}
Cx catanh(Cx a) {
    if (a.x == 0.0) return Cx{0.0, std::atan(a.y)};
    if (std::abs(a.x) == 1.0 && a.y == 0.0) return Cx{};
    if (std::abs(a.x) < 1.0 && a.y == 0.0) return Cx{std::log((1.0 + a.x) / (1.0 - a.x)) / 2.0, 0.0};
    const Cx l = cln(cdiv(Cx{1.0 + a.x, a.y}, Cx{1.0 - a.x, -a.y}));
    return Cx{0.5 * l.x, 0.5 * l.y};
}

Cx cfunc(int f, Cx a, Vec2 e) {
    switch (JuliaFunc(f)) {
    case JuliaFunc::Exp: {
        const double ex = std::exp(a.x);
        return Cx{ex * std::cos(a.y), ex * std::sin(a.y)};
    }
    case JuliaFunc::Ln: return cln(a);
    case JuliaFunc::Sin: return Cx{std::sin(a.x) * std::cosh(a.y), std::cos(a.x) * std::sinh(a.y)};
    case JuliaFunc::Sinh: return Cx{std::sinh(a.x) * std::cos(a.y), std::cosh(a.x) * std::sin(a.y)};
    case JuliaFunc::Cos: return Cx{std::cos(a.x) * std::cosh(a.y), -std::sin(a.x) * std::sinh(a.y)};
    case JuliaFunc::Cosh: return Cx{std::cosh(a.x) * std::cos(a.y), std::sinh(a.x) * std::sin(a.y)};
    case JuliaFunc::ASin: {  // -i ln(i z + sqrt(1 - z^2))
        Cx t = cmul(a, a);
        t = csqrt(Cx{1.0 - t.x, -t.y});
        t = cln(Cx{t.x - a.y, t.y + a.x});
        return Cx{t.y, -t.x};
    }
    case JuliaFunc::ACos: {  // -i ln(z + sqrt(z^2 - 1))
        Cx t = cmul(a, a);
        t = csqrt(Cx{t.x - 1.0, t.y});
        t = cln(Cx{t.x + a.x, t.y + a.y});
        return Cx{t.y, -t.x};
    }
    case JuliaFunc::ASinh: {
        Cx t = cmul(a, a);
        t = csqrt(Cx{t.x + 1.0, t.y});
        return cln(Cx{t.x + a.x, t.y + a.y});
    }
    case JuliaFunc::ACosh: {
        Cx t = cmul(a, a);
        t = csqrt(Cx{t.x - 1.0, t.y});
        return cln(Cx{t.x + a.x, t.y + a.y});
    }
    case JuliaFunc::ATanh: return catanh(a);
    case JuliaFunc::ATan: {
        if (a.x == 0.0 && a.y == 0.0) return Cx{};
        if (a.y == 0.0) return Cx{std::atan(a.x), 0.0};
        if (a.x == 0.0) {
            const Cx t = catanh(Cx{a.y, 0.0});
            return Cx{-t.y, t.x};
        }
        const Cx iz{-a.y, a.x};
        const Cx l = cln(cdiv(Cx{1.0 - iz.x, -iz.y}, Cx{1.0 + iz.x, iz.y}));
        return Cx{-0.5 * l.y, 0.5 * l.x};
    }
    case JuliaFunc::Tan: {
        const double x = 2.0 * a.x, y = 2.0 * a.y, den = std::cos(x) + std::cosh(y);
        if (den == 0.0) return Cx{};
        return Cx{std::sin(x) / den, std::sinh(y) / den};
    }
    case JuliaFunc::Tanh: {
        const double x = 2.0 * a.x, y = 2.0 * a.y, den = std::cosh(x) + std::cos(y);
        if (den == 0.0) return Cx{};
        return Cx{std::sinh(x) / den, std::sin(y) / den};
    }
    case JuliaFunc::Pwr: {
        if (a.x == 0.0 && a.y == 0.0) return Cx{};
        const Cx t = cmul(cln(a), Cx{e.x, e.y});
        const double ex = t.x < -690.0 ? 0.0 : std::exp(t.x);
        return Cx{ex * std::cos(t.y), ex * std::sin(t.y)};
    }
    default: return a;
    }
}

// f applied to each half of the duplex form (x - w, y + z), (x + w, y - z).
Q hfunc(const JuliaShape& j, const Q& q) {
    const Cx ra = cfunc(j.func, Cx{q.x - q.w, q.y + q.z}, j.exponent);
    const Cx rb = cfunc(j.func, Cx{q.x + q.w, q.y - q.z}, j.exponent);
    return Q{0.5 * (ra.x + rb.x), 0.5 * (ra.y + rb.y), 0.5 * (ra.y - rb.y), 0.5 * (rb.x - ra.x)};
}

bool is_cube(const JuliaShape& j) { return j.func == int(JuliaFunc::Cube); }
bool is_reciprocal(const JuliaShape& j) { return j.func == int(JuliaFunc::Reciprocal); }
bool is_hfunc(const JuliaShape& j) { return j.func <= int(JuliaFunc::Pwr); }

Q start(const JuliaShape& j, const Vec3& p) {
    return Q{p.x, p.y, p.z, (j.slice_dist - j.slice.x * p.x - j.slice.y * p.y - j.slice.z * p.z) / j.slice.w};
}

// One step of the map from q (whose norm was tested by the caller).
Q step_map(const JuliaShape& j, const Q& q) {
    Q r;
    if (!j.hypercomplex) {
        const double d = q.y * q.y + q.z * q.z + q.w * q.w, x2 = q.x * q.x;
        if (is_cube(j)) {
            const double t = 3.0 * x2 - d;
            r = Q{q.x * (x2 - 3.0 * d), q.y * t, q.z * t, q.w * t};
        } else {
            const double x = 2.0 * q.x;
            r = Q{x2 - d, x * q.y, x * q.z, x * q.w};
        }
    } else if (is_reciprocal(j)) {
        r = hreciprocal(q);
    } else if (is_hfunc(j)) {
        r = hfunc(j, q);
    } else {
        r = hsqr(q);  // sqr, and cube (POV-Ray 3.7's hypercomplex cube squares too)
    }
    return Q{r.x + j.c.x, r.y + j.c.y, r.z + j.c.z, r.w + j.c.w};
}

// The orbit from q0: returns the number of complete steps before escaping (n when bounded).
int orbit(const JuliaShape& j, Q q, double* stack, double& escape_norm) {
    put(stack, 0, q);
    for (int i = 1; i <= j.max_iteration; ++i) {
        const double n = norm2(q);
        if (n > j.exit_value) {
            escape_norm = n;
            return i - 1;
        }
        q = step_map(j, q);
        put(stack, i, q);
    }
    return j.max_iteration;
}

// POV-Ray's normal from the iterates 0..n (a gradient of the orbit's final norm).
Vec3 orbit_normal(const JuliaShape& j, const double* s, int n) {
    if (!j.hypercomplex) {
        double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
        Q q = at(s, 0);
        for (int i = 1; i <= n; ++i) {
            for (auto& r : m) {
                if (is_cube(j)) {
                    const double t = q.y * q.y + q.z * q.z + q.w * q.w, x2 = q.x * q.x;
                    const double x3 = x2 - t, x4 = 3.0 * x2 - t;
                    const double dt = 2.0 * (r[1] * q.y + r[2] * q.z + r[3] * q.w);
                    const double dt2 = 6.0 * q.x * r[0] - dt;
                    r[0] = (r[0] * x3 - q.x * dt) * 3.0;
                    r[1] = r[1] * x4 + q.y * dt2;
                    r[2] = r[2] * x4 + q.z * dt2;
                    r[3] = r[3] * x4 + q.w * dt2;
                } else {
                    const double t = r[0] * q.x - r[1] * q.y - r[2] * q.z - r[3] * q.w;
                    r[1] = r[0] * q.y + q.x * r[1];
                    r[2] = r[0] * q.z + q.x * r[2];
                    r[3] = r[0] * q.w + q.x * r[3];
                    r[0] = t;
                }
            }
            q = at(s, i);
        }
        Vec3 out;
        for (int k = 0; k < 3; ++k) out[k] = m[k][0] * q.x + m[k][1] * q.y + m[k][2] * q.z + m[k][3] * q.w;
        return out;
    }
    Q a = at(s, 0);
    double pw = 2.0;
    for (int i = 1; i < n; ++i) {
        const Q si = at(s, i);
        if (is_reciprocal(j)) {
            const Q r = hsqr(hreciprocal(si));
            a = hmul(a, Q{-r.x, -r.y, -r.z, -r.w});
        } else if (is_hfunc(j)) {
            a = hmul(hfunc(j, si), a);
        } else {
            a = hmul(si, a);
        }
        pw *= 2.0;
    }
    if (j.func != int(JuliaFunc::Sqr)) pw = 1.0;
    const Q e = at(s, n);
    const double n1 = e.x * pw, n2 = e.y * pw, n3 = e.z * pw, n4 = e.w * pw;
    return Vec3(a.x * n1 + a.y * n2 + a.z * n3 + a.w * n4, -a.y * n1 + a.x * n2 - a.w * n3 + a.z * n4,
                -a.z * n1 - a.w * n2 + a.x * n3 + a.y * n4);
}

thread_local std::vector<double> tl_stack;
thread_local std::vector<Crossing> tl_julia_crossings;

double* stack_for(const JuliaShape& j) {
    const std::size_t need = 4 * std::size_t(j.max_iteration + 1);
    if (tl_stack.size() < need) tl_stack.resize(need);
    return tl_stack.data();
}

// POV-Ray's D_Iteration: the orbit's state and the step to the next sample along u.
bool d_iterate(const JuliaShape& j, const Vec3& p, const Vec3& u, double& dist, double* s) {
    double en = 0.0;
    const int k = orbit(j, start(j, p), s, en);
    if (k == j.max_iteration) {
        dist = j.step;
        return true;
    }
    if (!j.hypercomplex) {
        // distance estimate from the product of the iterates
        Q a = at(s, 0);
        double pw = is_cube(j) ? 1.0 / 3.0 : 0.5;
        const double div = is_cube(j) ? 3.0 : 2.0;
        for (int i = 1; i <= k; ++i) {
            const Q b = at(s, i);
            a = Q{a.x * b.x - a.y * b.y - a.z * b.z - a.w * b.w, a.x * b.y + a.y * b.x + a.w * b.z - a.z * b.w,
                  a.x * b.z + a.z * b.x + a.y * b.w - a.w * b.y, a.x * b.w + a.w * b.x + a.z * b.y - a.y * b.z};
            pw /= div;
        }
        dist = pw * std::sqrt(en / norm2(a)) * std::log(en);
        if (!std::isfinite(dist)) dist = j.step;
        return false;
    }
    const Vec3 n = orbit_normal(j, s, k);
    double st = glm::dot(n, u);
    dist = j.step;
    if (st < -kTol) {
        st = -2.0 * st;
        if (en > j.step * st && en < 30.0 * j.step * st) dist = en / st;
    }
    return false;
}

// POV-Ray's Iteration (the inside test). Its hypercomplex function iteration starts from
// z = y (a slip in POV-Ray 3.7 that povtrace reproduces, docs/shapes.md).
bool orbit_inside(const JuliaShape& j, Vec3 p, double* s) {
    if (j.hypercomplex && is_hfunc(j)) p.z = p.y;
    double en;
    return orbit(j, start(j, p), s, en) == j.max_iteration;
}

}  // namespace

bool JuliaShape::iterate(const Vec3& p, double* stack, int& steps) const {
    double en;
    Vec3 q = p;
    if (hypercomplex && is_hfunc(*this)) q.z = q.y;  // as orbit_inside
    steps = orbit(*this, start(*this, q), stack, en);
    return steps == max_iteration;
}

bool JuliaShape::inside(const Vec3& p) const { return orbit_inside(*this, p, stack_for(*this)); }

void JuliaShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    const double len = glm::length(d);
    if (!(len > 0.0)) return;
    const Vec3 u = d / len;
    // the chord of the bounding sphere (centre 0), in distance along u
    const double b = glm::dot(o, u);
    const double disc = b * b - (glm::dot(o, o) - radius2);
    if (!(disc > 0.0)) return;
    const double h = std::sqrt(disc);
    const double s_max = -b + h;
    double depth = -b - h;
    if (lone) {
        // POV-Ray's own query: from the ray's origin, the first crossing only
        if (s_max < kTol) return;
        depth = std::max(depth, kTol);
    }
    double* s = stack_for(*this);
    std::vector<Crossing>& xs = tl_julia_crossings;
    xs.clear();
    Vec3 np = o + depth * u;
    double dist = 0.0;
    bool cur = d_iterate(*this, np, u, dist, s);
    const bool cur0 = cur;
    if (cur && lone) {  // starting inside: POV-Ray steps on by 2e-8 and looks again
        depth += 2.0 * kTol;
        if (depth > s_max) return;
        np = o + depth * u;
        cur = d_iterate(*this, np, u, dist, s);
    }
    const double depth0 = depth;
    if (cur && !lone) xs.push_back({depth / len, -1});  // inside where the line meets the bound
    double np_depth = depth;
    bool first_state = cur;
    while (depth < s_max) {
        Vec3 ip;
        bool next = cur;
        double dist_next = 0.0;
        bool crossed = false;
        for (;;) {
            if (dist < step) dist = step;
            if (np_depth + dist > s_max) {
                // POV-Ray stops here; in a CSG the last stretch up to the bound is sampled too,
                // so a set that fills its bound still has its far surface
                if (lone || !(np_depth < s_max)) break;
                dist = s_max - np_depth;
                ip = np;
                depth = np_depth;
                np_depth = s_max;
                np = o + np_depth * u;
                next = d_iterate(*this, np, u, dist_next, s);
                crossed = next != cur;
                break;
            }
            ip = np;
            depth = np_depth;
            np_depth += dist;
            np = o + np_depth * u;
            next = d_iterate(*this, np, u, dist_next, s);
            if (next != cur) {
                crossed = true;
                break;
            }
            dist = dist_next;
        }
        if (!crossed) break;
        // bisection between ip (state cur) and np
        while (dist > kTol) {
            dist *= 0.5;
            const Vec3 mid = ip + dist * u;
            if (orbit_inside(*this, mid, s) == cur) {
                ip = mid;
                depth += dist;
            }
        }
        if (!cur) depth += dist;  // the crossing is reported on its inside side, as POV-Ray does
        if (lone) {
            // one span: its other end has no surface
            const double t = depth / len;
            if (first_state) out.spans.push_back(Span{depth0 / len - 1.0, t, Boundary{}, Boundary{leaf, 0, false}});
            else out.spans.push_back(Span{t, s_max / len + 1.0, Boundary{leaf, 0, false}, Boundary{}});
            return;
        }
        xs.push_back({depth / len, 0});
        dist = dist_next;
        cur = next;
        depth = np_depth;
    }
    (void)cur0;
    if (lone) return;
    if (cur) xs.push_back({s_max / len, -1});
    spans_from_crossings(xs.data(), int(xs.size()), leaf, o, d, 0.0, wlo, whi, true, false,
                         [&](const Vec3& q) { return inside(q); }, [](const Crossing& c, bool) { return c.part; }, out);
}

Vec3 JuliaShape::normal(const Vec3& p, int, Vec2&) const {
    double* s = stack_for(*this);
    int k = 0;
    iterate(p, s, k);
    Vec3 n = orbit_normal(*this, s, k);
    if (!(glm::dot(n, n) > 0.0) || !std::isfinite(n.x + n.y + n.z)) n = p;
    return n;
}

AABB JuliaShape::bounds() const {
    const double r = std::sqrt(radius2);
    return AABB{Vec3(-r), Vec3(r)};
}

bool JuliaShape::solid() const { return true; }

}  // namespace pov::trace
