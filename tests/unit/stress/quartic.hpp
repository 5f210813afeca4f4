#pragma once
// Item 4: the torus' quartic solver (tracer/geometry/polynomial.hpp) on quartics built from
// known roots. The monic coefficients are formed exactly with CGAL::Gmpq from the double
// roots and rounded to double once. The truth for a simple root is the root of that double
// polynomial, isolated by an exact sign change (Gmpq) around the known root and bisected in
// __float128; the known root itself is the reference for double roots and clusters.
#include <CGAL/Gmpq.h>

#include <algorithm>
#include <cstdio>

#include "accuracy.hpp"
#include "tracer/geometry/polynomial.hpp"

namespace stress {

struct QuarticFigures {
    std::string family;
    uint64_t polys = 0, roots = 0, missed = 0, spurious = 0;
    double max_rel_err = 0;  // against the double polynomial's true roots (simple roots)
    double max_rel_err_known = 0;  // against the known roots
};

inline void monic_from_roots(const double* r, double* c) {
    CGAL::Gmpq q[5] = {1, 0, 0, 0, 0};  // q[k] coefficient of x^k, built by multiplying (x - r_i)
    int deg = 0;
    for (int i = 0; i < 4; ++i) {
        const CGAL::Gmpq ri(r[i]);
        for (int k = deg + 1; k >= 0; --k) q[k] = (k > 0 ? q[k - 1] : CGAL::Gmpq(0)) - ri * q[k];
        ++deg;
    }
    for (int k = 0; k < 5; ++k) c[k] = CGAL::to_double(q[k]);
}

inline CGAL::Gmpq eval_exact(const double* c, double x) {
    const CGAL::Gmpq X(x);
    CGAL::Gmpq v(c[4]);
    for (int k = 3; k >= 0; --k) v = v * X + CGAL::Gmpq(c[k]);
    return v;
}

// The double polynomial's root next to the known simple root r (nan if no exact sign change
// within relative 1e-8 of r).
inline double true_root_near(const double* c, double r) {
    const double w = std::max(std::abs(r) * 1e-8, 1e-300);
    double lo = r - w, hi = r + w;
    const int slo = CGAL::sign(eval_exact(c, lo)), shi = CGAL::sign(eval_exact(c, hi));
    if (slo == 0) return lo;
    if (shi == 0) return hi;
    if (slo == shi) return std::nan("");
    Q a = Q(lo), b = Q(hi);
    auto f = [&](Q x) {
        Q v = Q(c[4]);
        for (int k = 3; k >= 0; --k) v = v * x + Q(c[k]);
        return v;
    };
    const bool neg_lo = slo < 0;
    for (int it = 0; it < 300; ++it) {
        const Q m = (a + b) / 2;
        if (m <= a || m >= b) break;
        if ((f(m) < 0) == neg_lo) a = m;
        else b = m;
    }
    return double((a + b) / 2);
}

// families: "separated" (4 simple roots, magnitudes log-uniform in [1e-6, 1e6], random signs,
// pairwise relative gaps >= 10%), "spread" (roots 1e-6, 1e-2, 1e2, 1e6 scaled and signed at
// random), "double" (a double root and two simple ones), "cluster" (two simple roots with
// relative gap 1e-4 .. 1e-8 and two separated ones).
inline QuarticFigures quartic_family(const std::string& family, int polys, uint64_t seed) {
    Rng rng(seed);
    QuarticFigures f;
    f.family = family;
    for (int p = 0; p < polys; ++p) {
        double r[4];
        bool simple[4] = {true, true, true, true};
        auto mag = [&] { return (rng.uniform() < 0.5 ? -1.0 : 1.0) * rng.log_uniform(1e-6, 1e6); };
        // r[2], r[3]: simple roots at least 10% apart from each other and from `a`
        auto two_simple_roots_apart_from = [&](double a) {
            for (;;) {
                r[2] = mag();
                r[3] = mag();
                if (std::abs(r[2] - r[3]) > 0.1 * std::max(std::abs(r[2]), std::abs(r[3])) &&
                    std::abs(r[2] - a) > 0.1 * std::max(std::abs(r[2]), std::abs(a)) &&
                    std::abs(r[3] - a) > 0.1 * std::max(std::abs(r[3]), std::abs(a)))
                    return;
            }
        };
        if (family == "separated") {
            for (;;) {
                for (double& x : r) x = mag();
                bool ok = true;
                for (int i = 0; i < 4; ++i)
                    for (int j = i + 1; j < 4; ++j)
                        if (std::abs(r[i] - r[j]) < 0.1 * std::max(std::abs(r[i]), std::abs(r[j]))) ok = false;
                if (ok) break;
            }
        } else if (family == "spread") {
            const double s = rng.log_uniform(0.5, 2.0);
            const double base[4] = {1e-6, 1e-2, 1e2, 1e6};
            for (int i = 0; i < 4; ++i) r[i] = (rng.uniform() < 0.5 ? -1.0 : 1.0) * base[i] * s;
        } else if (family == "double") {
            const double a = mag();
            r[0] = r[1] = a;
            simple[0] = simple[1] = false;
            two_simple_roots_apart_from(a);
        } else {  // cluster
            const double a = mag();
            const double gap = rng.log_uniform(1e-8, 1e-4);
            r[0] = a;
            r[1] = a * (1.0 + gap);
            simple[0] = simple[1] = false;  // ill-conditioned: reported against the known roots only
            two_simple_roots_apart_from(a);
        }
        std::sort(r, r + 4);
        double c[5];
        monic_from_roots(r, c);
        double got[4];
        const int n = pov::trace::polynomial_roots(c, 4, -4e6, 4e6, got);
        ++f.polys;
        // Truth brackets: exact (Gmpq) signs of the double polynomial at the known roots and
        // at relative offsets 10^-1 .. 10^-15 around them; every sign change holds a root.
        std::vector<double> pts{-4e6, 4e6};
        for (double w : r) {
            pts.push_back(w);
            for (double k = 1e-1; k >= 1e-15; k *= 0.1) {
                pts.push_back(w * (1 - k));
                pts.push_back(w * (1 + k));
            }
        }
        std::sort(pts.begin(), pts.end());
        pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
        std::vector<std::pair<double, double>> brackets;
        int prev = CGAL::sign(eval_exact(c, pts[0]));
        for (std::size_t k = 1; k < pts.size(); ++k) {
            const int sg = CGAL::sign(eval_exact(c, pts[k]));
            if (sg == 0) brackets.push_back({pts[k], pts[k]});
            else if (prev != 0 && sg != prev) brackets.push_back({pts[k - 1], pts[k]});
            if (sg != 0) prev = sg;
        }
        f.roots += brackets.size();
        // a root of an ill-conditioned family is matched within 1e-6 (double roots move by
        // ~sqrt(eps) under coefficient rounding), a simple root within 1e-9
        const double widen = (family == "double" || family == "cluster") ? 1e-6 : 1e-9;
        auto in = [&](double x, const std::pair<double, double>& b) {
            const double m = widen * std::max(std::abs(b.first), std::abs(b.second));
            return x >= b.first - m && x <= b.second + m;
        };
        std::vector<bool> used(std::size_t(n), false);
        for (const auto& b : brackets) {
            int hit = -1;
            for (int k = 0; k < n && hit < 0; ++k)
                if (!used[std::size_t(k)] && in(got[k], b)) hit = k;
            if (hit < 0) {
                ++f.missed;
                continue;
            }
            used[std::size_t(hit)] = true;
            // the error against the known root it brackets, and the true root of a simple one
            for (int i = 0; i < 4; ++i) {
                if (!(r[i] >= b.first && r[i] <= b.second) && !(std::abs(r[i] - got[hit]) < 1e-6 * std::abs(r[i])))
                    continue;
                f.max_rel_err_known = std::max(f.max_rel_err_known, std::abs(got[hit] - r[i]) / std::abs(r[i]));
                if (simple[i]) {
                    const double t = true_root_near(c, r[i]);
                    if (!std::isnan(t)) f.max_rel_err = std::max(f.max_rel_err, std::abs(got[hit] - t) / std::abs(t));
                }
                break;
            }
        }
        for (int k = 0; k < n; ++k)
            if (!used[std::size_t(k)]) ++f.spurious;
    }
    return f;
}

}  // namespace stress
