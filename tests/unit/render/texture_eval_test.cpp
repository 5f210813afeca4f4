// Pigment and colour-map evaluation against POV-Ray 3.7 rules (values derived by hand).
#include <catch2/catch.hpp>

#include "scene/texture.hpp"

using namespace pov;

namespace {
ColorMap grey_map() {
    ColorMap m;
    m.entries = {{0.2, RGBFT(RGB(0.0))}, {0.6, RGBFT(RGB(1.0), 0.5, 0.25)}};
    return m;
}
}  // namespace

TEST_CASE("colour map: ends hold, interior blends all five channels") {
    const ColorMap m = grey_map();
    CHECK(m.eval(0.0).rgb.r == 0.0);
    CHECK(m.eval(0.9).rgb.r == 1.0);
    CHECK(m.eval(0.9).filter == 0.5);
    const RGBFT mid = m.eval(0.4);  // halfway between 0.2 and 0.6
    CHECK(mid.rgb.g == Approx(0.5));
    CHECK(mid.filter == Approx(0.25));
    CHECK(mid.transmit == Approx(0.125));
}

TEST_CASE("colour map: two entries at one value make a sharp step") {
    ColorMap m;
    m.entries = {{0.0, RGBFT(RGB(0.0))}, {0.5, RGBFT(RGB(0.0))}, {0.5, RGBFT(RGB(1.0))},
                 {1.0, RGBFT(RGB(1.0))}};
    CHECK(m.eval(0.4999).rgb.r == Approx(0.0));
    CHECK(m.eval(0.5).rgb.r == 0.0);  // exact hit takes the first entry with that value
    CHECK(m.eval(0.5001).rgb.r == Approx(1.0));
}

TEST_CASE("checker: unit cells, parity of floor sum, first colour at the origin cell") {
    Pigment p;
    p.kind = PatternKind::Checker;
    p.checker[0] = RGBFT(RGB(1.0));
    p.checker[1] = RGBFT(RGB(0.0));
    CHECK(p.eval({0.5, 0.5, 0.5}).rgb.r == 1.0);
    CHECK(p.eval({1.5, 0.5, 0.5}).rgb.r == 0.0);
    CHECK(p.eval({-0.5, 0.5, 0.5}).rgb.r == 0.0);
    CHECK(p.eval({-0.5, -0.5, 0.5}).rgb.r == 1.0);
    // POV-Ray 3.7 floors with a 1e-10 offset: x = -1e-9 is in cell -1, -1e-11 in cell 0,
    // and a face at y = -1e-17 stays in cell 0.
    CHECK(p.eval({-1e-9, 0.5, 0.5}).rgb.r == 0.0);
    CHECK(p.eval({-1e-11, 0.5, 0.5}).rgb.r == 1.0);
    CHECK(p.eval({0.5, -1e-17, 0.5}).rgb.r == 1.0);
}

TEST_CASE("checker follows the pigment transform") {
    Pigment p;
    p.kind = PatternKind::Checker;
    p.checker[0] = RGBFT(RGB(1.0));
    p.checker[1] = RGBFT(RGB(0.0));
    p.transform = Transform::scale({2.0, 2.0, 2.0});
    CHECK(p.eval({1.5, 0.5, 0.5}).rgb.r == 1.0);  // still in cell 0 after scaling by 2
    CHECK(p.eval({2.5, 0.5, 0.5}).rgb.r == 0.0);
}

TEST_CASE("gradient: fractional part of p.axis, default black-to-white ramp") {
    Pigment p;
    p.kind = PatternKind::Gradient;
    p.gradient_axis = {1.0, 0.0, 0.0};
    CHECK(p.eval({0.25, 0, 0}).rgb.r == Approx(0.25));
    CHECK(p.eval({2.5, 0, 0}).rgb.r == Approx(0.5));
    CHECK(p.eval({-0.25, 0, 0}).rgb.r == Approx(0.75));
    CHECK(p.eval({1.0, 0, 0}).rgb.r == 1.0);  // exactly 1 is not reduced (value > 1 only)
    CHECK(p.eval({3.0, 0, 0}).rgb.r == 0.0);
    // Values measured on POV-Ray 3.7: gradient <2,0,0> renders as gradient x.
    p.gradient_axis = {2.0, 0.0, 0.0};
    CHECK(p.eval({0.25, 0, 0}).rgb.r == Approx(0.25));
    p.has_map = true;
    p.map = grey_map();
    CHECK(p.eval({0.4, 0, 0}).rgb.r == Approx(0.5));
}
