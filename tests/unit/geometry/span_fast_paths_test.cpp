// The operators' fast paths against the plain definitions they shortcut: a - b must be
// exactly a * complement(b) (the same spans, ends, surfaces and sheets, bit for bit), for
// lists full of coincident, touching, zero-length and infinite ends. Plus hand-worked cases
// of the coincidence rule through the fast paths.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "tracer/geometry/csg_tree.hpp"

using namespace pov;
using namespace pov::trace;

namespace {
Leaf fa, fb;

// Span ends drawn from a few positions, each also a few ulps and a fraction of the
// coincidence tolerance away, so that equal, coincident and nearly coincident ends are
// common; lists may start at -inf, end at +inf, touch, or hold zero-length spans (as a
// leaf's roots can).
Hits random_hits(std::mt19937& rng, const Leaf& leaf, bool with_sheets) {
    static const double base[] = {-3.0, -1.0, 0.0, 0.5, 1.0, 2.0, 1e6};
    std::uniform_int_distribution<int> pick(0, 6), count(0, 3), jig(0, 5), coin(0, 3);
    auto value = [&] {
        const double v = base[pick(rng)];
        switch (jig(rng)) {
        case 1: return std::nextafter(v, kInf);
        case 2: return v + 0.4e-9 * std::max(1.0, std::abs(v));
        case 3: return v - 0.7e-9 * std::max(1.0, std::abs(v));
        case 4: return v + 3e-9 * std::max(1.0, std::abs(v));
        default: return v;
        }
    };
    std::vector<double> t;
    const int n = count(rng);
    for (int i = 0; i < 2 * n; ++i) t.push_back(value());
    std::sort(t.begin(), t.end());
    if (n > 0 && coin(rng) == 0) t.front() = -kInf;
    if (n > 0 && coin(rng) == 0) t.back() = kInf;
    Hits h;
    for (int i = 0; i < n; ++i)
        h.spans.push_back(Span{t[std::size_t(2 * i)], t[std::size_t(2 * i + 1)],
                               Boundary{coin(rng) ? &leaf : nullptr, 2 * i, coin(rng) == 0},
                               Boundary{coin(rng) ? &leaf : nullptr, 2 * i + 1, coin(rng) == 0}});
    if (with_sheets) {
        const int m = count(rng);
        std::vector<double> s;
        for (int i = 0; i < m; ++i) s.push_back(value());
        std::sort(s.begin(), s.end());
        for (double x : s) h.sheets.push_back(Sheet{x, Boundary{&leaf, 7, false}, coin(rng) == 0});
    }
    return h;
}

// Equal values, NaN matching NaN.
bool same_t(double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); }

bool same(const Boundary& x, const Boundary& y) { return x.leaf == y.leaf && x.part == y.part && x.flip == y.flip; }

void require_same(const Hits& x, const Hits& y) {
    REQUIRE(x.spans.size() == y.spans.size());
    for (std::size_t i = 0; i < x.spans.size(); ++i) {
        CHECK(same_t(x.spans[i].t0, y.spans[i].t0));
        CHECK(same_t(x.spans[i].t1, y.spans[i].t1));
        CHECK(same(x.spans[i].b0, y.spans[i].b0));
        CHECK(same(x.spans[i].b1, y.spans[i].b1));
    }
    REQUIRE(x.sheets.size() == y.sheets.size());
    for (std::size_t i = 0; i < x.sheets.size(); ++i) {
        CHECK(same_t(x.sheets[i].t, y.sheets[i].t));
        CHECK(same(x.sheets[i].b, y.sheets[i].b));
        CHECK(x.sheets[i].inner == y.sheets[i].inner);
    }
}

// One span with ends from the same positions, in either order, sometimes infinite or NaN:
// the closed forms must make the sweep's decisions even for spans no shape produces.
Hits random_one(std::mt19937& rng, const Leaf& leaf) {
    static const double base[] = {-kInf, -1.0, 0.0, 1.0, 2.0, 1e6, kInf, std::nan("")};
    std::uniform_int_distribution<int> pick(0, 15), jig(0, 3), coin(0, 1);
    auto value = [&] {
        const int i = pick(rng);
        const double v = base[i < 8 ? i : 1 + i % 5];
        if (!std::isfinite(v)) return v;
        switch (jig(rng)) {
        case 1: return std::nextafter(v, kInf);
        case 2: return v + 0.6e-9 * std::max(1.0, std::abs(v));
        case 3: return v - 2e-9 * std::max(1.0, std::abs(v));
        default: return v;
        }
    };
    const double t0 = value(), t1 = value();
    Hits h;
    h.spans.push_back(Span{t0, t1, Boundary{&leaf, 0, coin(rng) == 0}, Boundary{&leaf, 1, coin(rng) == 0}});
    return h;
}

void require_spans(const SpanList& x, const SpanList& y) {
    Hits hx, hy;
    hx.spans = x;
    hy.spans = y;
    require_same(hx, hy);
}

Hits one(const Leaf& l, double t0, double t1) {
    Hits h;
    h.spans.push_back(Span{t0, t1, Boundary{&l, 0, false}, Boundary{&l, 1, false}});
    return h;
}
}  // namespace

TEST_CASE("a - b equals a * complement(b) exactly", "[geometry][spans]") {
    std::mt19937 rng(12345);
    for (int iter = 0; iter < 20000; ++iter) {
        const bool sheets = iter % 3 == 0;
        const Hits a = random_hits(rng, fa, sheets), b = random_hits(rng, fb, sheets);
        Hits fast = a;
        combine_difference(fast, b);
        Hits c = b, plain = a;
        complement(c);
        combine_intersection(plain, c);
        INFO("case " << iter);
        require_same(fast, plain);
        SpanList general;
        detail::sweep_general(a.spans, c.spans, true, false, general);
        require_spans(fast.spans, general);
    }
}

TEST_CASE("the one-span closed forms make the sweep's decisions", "[geometry][spans]") {
    std::mt19937 rng(777);
    for (int iter = 0; iter < 40000; ++iter) {
        const Hits a = random_one(rng, fa), b = random_one(rng, fb);
        INFO("case " << iter << ": [" << a.spans[0].t0 << ", " << a.spans[0].t1 << "] op [" << b.spans[0].t0
                     << ", " << b.spans[0].t1 << "]");
        SpanList general;
        Hits x = a;
        combine_intersection(x, b);
        detail::sweep_general(a.spans, b.spans, true, false, general);
        require_spans(x.spans, general);
        x = a;
        combine_merge(x, b);
        detail::sweep_general(a.spans, b.spans, false, false, general);
        require_spans(x.spans, general);
        x = a;
        apply_clip(x, b);
        detail::sweep_general(a.spans, b.spans, true, true, general);
        require_spans(x.spans, general);
        x = a;
        combine_difference(x, b);
        Hits c = b;
        complement(c);
        detail::sweep_general(a.spans, c.spans, true, false, general);
        require_spans(x.spans, general);
    }
}

TEST_CASE("a - b through the fast path: coincident faces", "[geometry][spans]") {
    SECTION("a common exit face is removed, the cut surface is b's entry, flipped") {
        Hits a = one(fa, 0, 2);
        combine_difference(a, one(fb, 1, 2 + 1e-12));
        REQUIRE(a.spans.size() == 1);
        CHECK(a.spans[0].t0 == 0.0);
        CHECK(a.spans[0].t1 == 1.0);
        CHECK(a.spans[0].b1.leaf == &fb);
        CHECK(a.spans[0].b1.flip);
    }
    SECTION("b inside a splits it in two") {
        Hits a = one(fa, 0, 4);
        combine_difference(a, one(fb, 1, 2));
        REQUIRE(a.spans.size() == 2);
        CHECK(a.spans[0].t1 == 1.0);
        CHECK(a.spans[1].t0 == 2.0);
        CHECK(a.spans[1].b0.leaf == &fb);
        CHECK(a.spans[1].b0.flip);
        CHECK(a.spans[1].b1.leaf == &fa);
        CHECK_FALSE(a.spans[1].b1.flip);
    }
    SECTION("A - A within rounding is empty") {
        Hits a = one(fa, 1, 3);
        combine_difference(a, one(fb, 1 - 1e-10, 3 + 1e-10));
        CHECK(a.spans.empty());
    }
    SECTION("a sliver of rounding size between two subtracted spans is dropped") {
        Hits b;
        b.spans.push_back(Span{-1, 1, Boundary{&fb, 0, false}, Boundary{&fb, 1, false}});
        b.spans.push_back(Span{1 + 1e-12, 5, Boundary{&fb, 2, false}, Boundary{&fb, 3, false}});
        Hits a = one(fa, 0, 3);
        combine_difference(a, b);
        CHECK(a.spans.empty());
    }
}
