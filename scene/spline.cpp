// The four interpolation rules of SDL splines (docs/functions.md, "Splines").
#include "scene/spline.hpp"

#include <algorithm>

namespace pov {

void Spline::insert(double t, const std::array<double, 5>& v) {
    second_.clear();
    if (!entries.empty() && t >= entries.back().t) {
        // POV-Ray finds the slot "past the end" for t equal to the last parameter and writes the
        // value there, where it is never read: a repeated last parameter keeps its first value.
        if (t == entries.back().t) return;
        entries.push_back({t, v});
        return;
    }
    auto it = std::lower_bound(entries.begin(), entries.end(), t,
                               [](const Entry& e, double x) { return e.t < x; });
    if (it != entries.end() && it->t == t) {
        it->v = v;
        return;
    }
    entries.insert(it, Entry{t, v});
}

// Natural cubic spline (second derivative 0 at both ends): the tridiagonal system for the
// second derivatives, solved by forward elimination and back substitution.
void Spline::natural_seconds(std::vector<std::array<double, 5>>& z) const {
    const std::size_t n = entries.size();
    z.assign(n, std::array<double, 5>{0, 0, 0, 0, 0});
    if (n < 3) return;
    std::vector<double> h(n - 1), slope(n - 1), diag(n), rhs(n);
    for (int k = 0; k < 5; ++k) {
        for (std::size_t i = 0; i + 1 < n; ++i) {
            h[i] = entries[i + 1].t - entries[i].t;
            slope[i] = (entries[i + 1].v[std::size_t(k)] - entries[i].v[std::size_t(k)]) / h[i];
        }
        diag[1] = 2.0 * (h[0] + h[1]);
        rhs[1] = 6.0 * (slope[1] - slope[0]);
        for (std::size_t i = 2; i + 1 < n; ++i) {
            diag[i] = 2.0 * (h[i] + h[i - 1]) - h[i - 1] * h[i - 1] / diag[i - 1];
            rhs[i] = 6.0 * (slope[i] - slope[i - 1]) - h[i - 1] * rhs[i - 1] / diag[i - 1];
        }
        for (std::size_t i = n - 2; i > 0; --i)
            z[i][std::size_t(k)] = (rhs[i] - h[i] * z[i + 1][std::size_t(k)]) / diag[i];
    }
}

void Spline::prepare() {
    second_.clear();
    if (kind == Kind::Natural) natural_seconds(second_);
}

namespace {

double lerp_at(const Spline::Entry& a, const Spline::Entry& b, int k, double t) {
    return a.v[std::size_t(k)] + (t - a.t) * (b.v[std::size_t(k)] - a.v[std::size_t(k)]) / (b.t - a.t);
}

// The parabola through three entries (Lagrange form).
double parabola_at(const Spline::Entry& a, const Spline::Entry& b, const Spline::Entry& c, int k, double t) {
    const auto K = std::size_t(k);
    const double la = (t - b.t) * (t - c.t) / ((a.t - b.t) * (a.t - c.t));
    const double lb = (t - a.t) * (t - c.t) / ((b.t - a.t) * (b.t - c.t));
    const double lc = (t - a.t) * (t - b.t) / ((c.t - a.t) * (c.t - b.t));
    return la * a.v[K] + lb * b.v[K] + lc * c.v[K];
}

// Catmull-Rom on [b, c] with neighbours a and d: a cubic Hermite piece whose tangents are the
// means of the two chord slopes at each end, scaled to the segment's length.
double catmull_rom_at(const Spline::Entry& a, const Spline::Entry& b, const Spline::Entry& c,
                      const Spline::Entry& d, int k, double t) {
    const auto K = std::size_t(k);
    const double len = c.t - b.t;
    const double s = (t - b.t) / len;
    const double mid = (c.v[K] - b.v[K]) / len;
    const double m0 = 0.5 * ((b.v[K] - a.v[K]) / (b.t - a.t) + mid) * len;
    const double m1 = 0.5 * ((d.v[K] - c.v[K]) / (d.t - c.t) + mid) * len;
    const double s2 = s * s, s3 = s2 * s;
    return b.v[K] * (2 * s3 - 3 * s2 + 1) + c.v[K] * (3 * s2 - 2 * s3) + m0 * (s3 - 2 * s2 + s) + m1 * (s3 - s2);
}

// Natural cubic on [a, b] given the second derivatives za, zb there.
double natural_at(const Spline::Entry& a, const Spline::Entry& b, double za, double zb, int k, double t) {
    const auto K = std::size_t(k);
    const double h = b.t - a.t, d = t - a.t;
    const double first = (b.v[K] - a.v[K]) / h - h * (zb + 2.0 * za) / 6.0;
    return a.v[K] + d * (first + d * (za / 2.0 + d * (zb - za) / (6.0 * h)));
}

}  // namespace

void Spline::eval(double t, double out[5]) const {
    for (int k = 0; k < 5; ++k) out[k] = 0.0;
    const int n = int(entries.size());
    if (n == 0) return;
    const int last = n - 1;
    auto copy = [&](int i) {
        for (int k = 0; k < 5; ++k) out[k] = entries[std::size_t(i)].v[std::size_t(k)];
    };
    if (n == 1) return copy(0);
    // `hi`: the first entry whose t is >= the parameter; 0 at or before the first entry, n at
    // or after the last (POV-Ray's segment search).
    int hi;
    if (t <= entries.front().t) hi = 0;
    else if (t >= entries.back().t) hi = n;
    else
        hi = int(std::lower_bound(entries.begin(), entries.end(), t,
                                  [](const Entry& e, double x) { return e.t < x; }) - entries.begin());
    const auto E = [&](int i) -> const Entry& { return entries[std::size_t(i)]; };
    if (kind == Kind::Cubic) {
        if (last == 1) {
            for (int k = 0; k < 5; ++k) out[k] = 0.5 * (E(0).v[std::size_t(k)] + E(1).v[std::size_t(k)]);
        } else if (hi < 2) {
            copy(1);
        } else if (hi >= last) {
            copy(last - 1);
        } else {
            for (int k = 0; k < 5; ++k) out[k] = catmull_rom_at(E(hi - 2), E(hi - 1), E(hi), E(hi + 1), k, t);
        }
        return;
    }
    if (hi == 0) return copy(0);
    if (hi > last) return copy(last);
    switch (kind) {
        case Kind::Linear:
            for (int k = 0; k < 5; ++k) out[k] = lerp_at(E(hi - 1), E(hi), k, t);
            break;
        case Kind::Quadratic:
            if (last == 1) {
                for (int k = 0; k < 5; ++k) out[k] = lerp_at(E(0), E(1), k, t);
            } else {
                // the parabola through the segment's two ends and the entry before it (after
                // it for the first segment)
                const int a = hi > 1 ? hi - 2 : 0;
                for (int k = 0; k < 5; ++k) out[k] = parabola_at(E(a), E(a + 1), E(a + 2), k, t);
            }
            break;
        case Kind::Natural: {
            std::vector<std::array<double, 5>> local;
            const std::vector<std::array<double, 5>>* z = &second_;
            if (second_.size() != entries.size()) {
                natural_seconds(local);
                z = &local;
            }
            for (int k = 0; k < 5; ++k)
                out[k] = natural_at(E(hi - 1), E(hi), (*z)[std::size_t(hi - 1)][std::size_t(k)],
                                    (*z)[std::size_t(hi)][std::size_t(k)], k, t);
            break;
        }
        case Kind::Cubic: break;
    }
}

}  // namespace pov
