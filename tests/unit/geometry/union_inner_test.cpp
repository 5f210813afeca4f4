// Nested unions keep the surfaces of one child that lie inside another (POV-Ray's union keeps
// every child crossing; docs/povray-3.7.md §1) as inner crossings, which the enclosing operators keep
// or drop by the sheet inside rules. Span lists written by hand; expected crossings worked out
// from the definitions: union A = [0, 2], B = [1, 3] has inner surfaces at t = 1 (B's entry,
// inside A) and t = 2 (A's exit, inside B).
#include <catch2/catch.hpp>

#include "tracer/geometry/csg_tree.hpp"

using namespace pov;
using namespace pov::trace;

namespace {
Leaf leaf_a, leaf_b, leaf_c;
const Leaf* const kA = &leaf_a;
const Leaf* const kB = &leaf_b;
const Leaf* const kC = &leaf_c;

Hits span(const Leaf* l, double t0, double t1) {
    Hits h;
    h.spans.push_back(Span{t0, t1, Boundary{l, 0, false}, Boundary{l, 1, false}});
    return h;
}

Hits union_ab() {
    Hits h = span(kA, 0.0, 2.0);
    combine_union(h, span(kB, 1.0, 3.0));
    return h;
}
}  // namespace

TEST_CASE("union of overlapping children reports the inner surfaces", "[geometry][spans][union]") {
    const Hits h = union_ab();
    REQUIRE(h.spans.size() == 1);
    CHECK(h.spans[0].t0 == 0.0);
    CHECK(h.spans[0].t1 == 3.0);
    REQUIRE(h.sheets.size() == 2);
    CHECK(h.sheets[0].t == 1.0);
    CHECK(h.sheets[0].b.leaf == kB);
    CHECK(h.sheets[0].b.part == 0);  // B's entry face: the ray enters B there
    CHECK(h.sheets[0].inner);
    CHECK(h.sheets[1].t == 2.0);
    CHECK(h.sheets[1].b.leaf == kA);
    CHECK(h.sheets[1].b.part == 1);  // A's exit face
    CHECK(h.sheets[1].inner);
}

TEST_CASE("union without overlap, touching or identical children has no inner surface", "[geometry][spans][union]") {
    Hits d = span(kA, 0.0, 1.0);
    combine_union(d, span(kB, 2.0, 3.0));
    CHECK(d.sheets.empty());
    Hits t = span(kA, 0.0, 1.0);
    combine_union(t, span(kB, 1.0, 2.0));  // shared face: coincident, no internal surface
    CHECK(t.sheets.empty());
    REQUIRE(t.spans.size() == 1);
    Hits s = span(kA, 0.0, 1.0);
    combine_union(s, span(kB, 0.0, 1.0));
    CHECK(s.sheets.empty());
    // A child inside another, its surfaces within rounding of the outer one's: none either.
    Hits r = span(kA, 0.0, 2.0);
    combine_union(r, span(kB, 1e-12, 2.0 - 1e-12));
    CHECK(r.sheets.empty());
}

TEST_CASE("inner surfaces of a union in an intersection, difference, merge", "[geometry][spans][union]") {
    SECTION("intersection keeps those strictly inside the other operand") {
        Hits h = union_ab();
        combine_intersection(h, span(kC, 1.5, 5.0));
        REQUIRE(h.spans.size() == 1);
        CHECK(h.spans[0].t0 == 1.5);
        CHECK(h.spans[0].t1 == 3.0);
        REQUIRE(h.sheets.size() == 1);
        CHECK(h.sheets[0].t == 2.0);
        CHECK(h.sheets[0].b.leaf == kA);
    }
    SECTION("difference keeps those outside the subtracted operand") {
        Hits h = union_ab();
        Hits c = span(kC, 1.5, 5.0);
        complement(c);
        combine_intersection(h, c);
        REQUIRE(h.spans.size() == 1);
        CHECK(h.spans[0].t1 == 1.5);
        REQUIRE(h.sheets.size() == 1);
        CHECK(h.sheets[0].t == 1.0);
        CHECK(h.sheets[0].b.leaf == kB);
    }
    SECTION("merge keeps those outside the other operand") {
        Hits h = union_ab();
        combine_merge(h, span(kC, 1.5, 5.0));
        REQUIRE(h.sheets.size() == 1);
        CHECK(h.sheets[0].t == 1.0);
    }
    SECTION("an inner surface on another operand's surface is dropped (that surface bounds the result)") {
        Hits h = union_ab();
        combine_intersection(h, span(kC, 2.0, 5.0));
        CHECK(h.sheets.empty());
        Hits m = union_ab();
        combine_merge(m, span(kC, 2.0, 5.0));
        REQUIRE(m.sheets.size() == 1);
        CHECK(m.sheets[0].t == 1.0);
    }
    SECTION("a clip keeps those strictly inside it") {
        Hits h = union_ab();
        apply_clip(h, span(kC, 1.5, 5.0));
        REQUIRE(h.sheets.size() == 1);
        CHECK(h.sheets[0].t == 2.0);
    }
    SECTION("union keeps all of them") {
        Hits h = union_ab();
        combine_union(h, span(kC, 10.0, 11.0));
        CHECK(h.sheets.size() == 2);
    }
}

TEST_CASE("complement (inverse, subtracted operand) drops inner surfaces, keeps thin sheets", "[geometry][spans][union]") {
    Hits h = union_ab();
    h.sheets.push_back(Sheet{2.5, Boundary{kC, 0, false}});
    complement(h);
    REQUIRE(h.sheets.size() == 1);
    CHECK(h.sheets[0].t == 2.5);
    CHECK_FALSE(h.sheets[0].inner);
}

TEST_CASE("inner surfaces only in the sheet window, nested unions keep the children's", "[geometry][spans][union]") {
    Hits w = span(kA, 0.0, 2.0);
    combine_union(w, span(kB, 1.0, 3.0), 1.5, 10.0);
    REQUIRE(w.sheets.size() == 1);
    CHECK(w.sheets[0].t == 2.0);

    // union { union { A B } C } with C = [2.5, 4]: B's exit at 3 lies inside C, C's entry at
    // 2.5 inside B; A and B's inner surfaces stay.
    Hits h = union_ab();
    combine_union(h, span(kC, 2.5, 4.0));
    REQUIRE(h.sheets.size() == 4);
    CHECK(h.sheets[0].t == 1.0);
    CHECK(h.sheets[1].t == 2.0);
    CHECK(h.sheets[2].t == 2.5);
    CHECK(h.sheets[2].b.leaf == kC);
    CHECK(h.sheets[3].t == 3.0);
    CHECK(h.sheets[3].b.leaf == kB);
}
