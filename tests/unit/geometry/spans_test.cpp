// Interval algebra of CSG nodes, with hand-written span lists.
#include <catch2/catch.hpp>

#include "tracer/geometry/csg_tree.hpp"

using namespace pov;
using namespace pov::trace;

namespace {
Leaf la, lb, lc;

Hits spans(const Leaf& l, std::initializer_list<std::pair<double, double>> s) {
    Hits h;
    for (auto [a, b] : s) h.spans.push_back(Span{a, b, Boundary{&l, 0, false}, Boundary{&l, 1, false}});
    return h;
}

struct Expect {
    double t0, t1;
    const Leaf* l0;
    const Leaf* l1;
    bool f0, f1;
};

void check(const Hits& h, std::initializer_list<Expect> e) {
    REQUIRE(h.spans.size() == e.size());
    std::size_t i = 0;
    for (const Expect& x : e) {
        const Span& s = h.spans[i++];
        CHECK(s.t0 == x.t0);
        CHECK(s.t1 == x.t1);
        CHECK(s.b0.leaf == x.l0);
        CHECK(s.b1.leaf == x.l1);
        CHECK(s.b0.flip == x.f0);
        CHECK(s.b1.flip == x.f1);
    }
}
}  // namespace

TEST_CASE("union of overlapping and disjoint spans", "[geometry][spans]") {
    Hits a = spans(la, {{0, 2}, {5, 6}});
    combine_merge(a, spans(lb, {{1, 3}, {7, 8}}));
    check(a, {{0, 3, &la, &lb, false, false}, {5, 6, &la, &la, false, false}, {7, 8, &lb, &lb, false, false}});
}

TEST_CASE("intersection keeps the overlap with the inner surfaces", "[geometry][spans]") {
    Hits a = spans(la, {{0, 4}, {6, 9}});
    combine_intersection(a, spans(lb, {{1, 7}}));
    check(a, {{1, 4, &lb, &la, false, false}, {6, 7, &la, &lb, false, false}});
}

TEST_CASE("difference flips the subtracted surfaces", "[geometry][spans]") {
    Hits a = spans(la, {{0, 10}});
    Hits b = spans(lb, {{2, 3}, {8, 12}});
    complement(b);
    combine_intersection(a, b);
    // [0,2] ends on B's entry (flipped), [3,8] starts at B's exit (flipped), ends on B's entry
    check(a, {{0, 2, &la, &lb, false, true}, {3, 8, &lb, &lb, true, true}});
}

TEST_CASE("complement of a finite list and of the empty list", "[geometry][spans]") {
    Hits a = spans(la, {{1, 2}});
    complement(a);
    REQUIRE(a.spans.size() == 2);
    CHECK(a.spans[0].t0 == -kInf);
    CHECK(a.spans[0].t1 == 1.0);
    CHECK(a.spans[0].b0.leaf == nullptr);
    CHECK(a.spans[0].b1.flip);
    CHECK(a.spans[1].t0 == 2.0);
    CHECK(a.spans[1].t1 == kInf);
    Hits e;
    complement(e);
    REQUIRE(e.spans.size() == 1);
    CHECK(e.spans[0].t0 == -kInf);
    CHECK(e.spans[0].t1 == kInf);
    complement(e);
    CHECK(e.spans.empty());
    complement(a);  // double complement restores, with the original orientation
    check(a, {{1, 2, &la, &la, false, false}});
}

TEST_CASE("coincident surfaces: entries before exits, zero-length spans dropped", "[geometry][spans]") {
    SECTION("touching union has no internal surface") {
        Hits a = spans(la, {{0, 1}});
        combine_merge(a, spans(lb, {{1, 2}}));
        check(a, {{0, 2, &la, &lb, false, false}});
    }
    SECTION("touching intersection is empty") {
        Hits a = spans(la, {{0, 1}});
        combine_intersection(a, spans(lb, {{1, 2}}));
        CHECK(a.spans.empty());
    }
    SECTION("A - B with a common exit face removes the face") {
        Hits a = spans(la, {{0, 2}});
        Hits b = spans(lb, {{1, 2}});
        complement(b);
        combine_intersection(a, b);
        check(a, {{0, 1, &la, &lb, false, true}});
    }
    SECTION("A - B with a common entry face") {
        Hits a = spans(la, {{0, 2}});
        Hits b = spans(lb, {{0, 1}});
        complement(b);
        combine_intersection(a, b);
        check(a, {{1, 2, &lb, &la, true, false}});
    }
    SECTION("A - A is empty, A * A is A") {
        Hits a = spans(la, {{0, 2}});
        Hits b = spans(lb, {{0, 2}});
        complement(b);
        combine_intersection(a, b);
        CHECK(a.spans.empty());
        Hits c = spans(la, {{0, 2}});
        combine_intersection(c, spans(lb, {{0, 2}}));
        // at equal t the left operand is processed first: B's entry completes the
        // intersection, A's exit ends it
        check(c, {{0, 2, &lb, &la, false, false}});
    }
}

TEST_CASE("sheets follow POV-Ray's inside rules", "[geometry][spans]") {
    Hits vol = spans(la, {{0, 2}});
    Hits tri;
    tri.sheets.push_back(Sheet{1.0, Boundary{&lb, 0, false}});
    tri.sheets.push_back(Sheet{3.0, Boundary{&lb, 0, false}});
    SECTION("union keeps all") {
        Hits a = vol;
        combine_union(a, tri);
        CHECK(a.sheets.size() == 2);
        CHECK(a.spans.size() == 1);
    }
    SECTION("merge keeps sheets outside the other volume") {
        Hits a = vol;
        combine_merge(a, tri);
        REQUIRE(a.sheets.size() == 1);
        CHECK(a.sheets[0].t == 3.0);
    }
    SECTION("intersection keeps sheets inside, and the thin operand has no volume") {
        Hits a = vol;
        combine_intersection(a, tri);
        REQUIRE(a.sheets.size() == 1);
        CHECK(a.sheets[0].t == 1.0);
        CHECK(a.spans.empty());
    }
    SECTION("difference vol - thin keeps the volume and the sheet inside it") {
        Hits a = vol, b = tri;
        complement(b);  // inverse of a thin surface: inside everywhere
        combine_intersection(a, b);
        REQUIRE(a.sheets.size() == 1);
        CHECK(a.sheets[0].t == 1.0);
        check(a, {{0, 2, &la, &la, false, false}});
    }
}

TEST_CASE("clipped_by hides the clip's surfaces", "[geometry][spans]") {
    Hits a = spans(la, {{0, 4}});
    a.sheets.push_back(Sheet{5.0, Boundary{&la, 0, false}});
    apply_clip(a, spans(lc, {{1, 10}}));
    REQUIRE(a.spans.size() == 1);
    CHECK(a.spans[0].t0 == 1.0);
    CHECK(a.spans[0].b0.leaf == nullptr);  // the cut is open
    CHECK(a.spans[0].t1 == 4.0);
    CHECK(a.spans[0].b1.leaf == &la);
    CHECK(a.sheets.size() == 1);
}
