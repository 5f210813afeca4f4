// Patterns, waves, warps and map lookup against POV-Ray 3.7's rules (pattern/pattern.cpp,
// pattern/warps.cpp, texture/pigment.cpp). Expected values derived by hand from those rules.
#include <catch2/catch.hpp>

#include <cmath>

#include "tracer/texture/material.hpp"

using namespace pov;
using namespace pov::tex;

namespace {
ColorMap grey_map() {
    ColorMap m;
    m.entries = {{0.2, RGBFT(RGB(0.0))}, {0.6, RGBFT(RGB(1.0), 0.5, 0.25)}};
    return m;
}

Pigment checker(RGB a, RGB b) {
    Pigment p;
    p.pattern.type = PatternType::checker;
    p.pattern.frequency = 0.0;
    p.map_kind = Pigment::MapKind::Color;
    p.map.entries = {{0.0, RGBFT(a)}, {1.0, RGBFT(b)}};
    return p;
}

Pigment gradient_x() {
    Pigment p;
    p.pattern.type = PatternType::gradient;
    p.pattern.gradient = {1.0, 0.0, 0.0};
    return p;
}

double value_of(PatternType t, const Vec3& at) {
    Pattern p;
    p.type = t;
    p.frequency = (pattern_info(t).flags & kNoFreq) ? 0.0 : 1.0;
    return PatternEval(p, 2)(at);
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

TEST_CASE("map search: POV-Ray's Search_Blend_Map") {
    const std::vector<double> v = {0.0, 0.5, 0.5, 1.0};
    MapPick m = search_map(v, 0.25);
    CHECK(m.prev == 0);
    CHECK(m.cur == 1);
    CHECK(m.f == Approx(0.5));
    m = search_map(v, 0.5);  // exact hit: the first entry with that value, alone
    CHECK(m.prev == 1);
    CHECK(m.cur == 1);
    m = search_map(v, 0.5001);  // past a repeated value: blends from the second one
    CHECK(m.prev == 2);
    CHECK(m.cur == 3);
    m = search_map(v, 7.0);
    CHECK(m.prev == 3);
    CHECK(m.cur == 3);
    m = search_map({0.3, 0.6}, 0.1);  // below the first entry: the first alone
    CHECK(m.prev == 0);
    CHECK(m.cur == 0);
}

TEST_CASE("checker: unit cells, parity of floor sum, first colour at the origin cell") {
    TexturePool pool;
    const Pigment p = checker(RGB(1.0), RGB(0.0));
    const PigmentEval& e = *pool.pigment(p);
    CHECK(e.eval({0.5, 0.5, 0.5}).rgb.r == 1.0);
    CHECK(e.eval({1.5, 0.5, 0.5}).rgb.r == 0.0);
    CHECK(e.eval({-0.5, 0.5, 0.5}).rgb.r == 0.0);
    CHECK(e.eval({-0.5, -0.5, 0.5}).rgb.r == 1.0);
    // POV-Ray 3.7 floors with a 1e-10 offset: x = -1e-9 is in cell -1, -1e-11 in cell 0,
    // and a face at y = -1e-17 stays in cell 0.
    CHECK(e.eval({-1e-9, 0.5, 0.5}).rgb.r == 0.0);
    CHECK(e.eval({-1e-11, 0.5, 0.5}).rgb.r == 1.0);
    CHECK(e.eval({0.5, -1e-17, 0.5}).rgb.r == 1.0);
}

TEST_CASE("a pattern follows its transforms") {
    TexturePool pool;
    Pigment p = checker(RGB(1.0), RGB(0.0));
    p.pattern.add_transform(Transform::scale({2.0, 2.0, 2.0}));
    const PigmentEval& e = *pool.pigment(p);
    CHECK(e.eval({1.5, 0.5, 0.5}).rgb.r == 1.0);  // still in cell 0 after scaling by 2
    CHECK(e.eval({2.5, 0.5, 0.5}).rgb.r == 0.0);
}

TEST_CASE("gradient: fractional part of p.axis, default black-to-white ramp") {
    TexturePool pool;
    const PigmentEval& e = *pool.pigment(gradient_x());
    CHECK(e.eval({0.25, 0, 0}).rgb.r == Approx(0.25));
    CHECK(e.eval({2.5, 0, 0}).rgb.r == Approx(0.5));
    CHECK(e.eval({-0.25, 0, 0}).rgb.r == Approx(0.75));
    CHECK(e.eval({1.0, 0, 0}).rgb.r == 1.0);  // exactly 1 is not reduced (value > 1 only)
    CHECK(e.eval({3.0, 0, 0}).rgb.r == 0.0);
    Pigment m = gradient_x();
    m.map_kind = Pigment::MapKind::Color;
    m.map = grey_map();
    TexturePool pool2;
    CHECK(pool2.pigment(m)->eval({0.4, 0, 0}).rgb.r == Approx(0.5));
}

TEST_CASE("waves: ramp, triangle, sine, scallop, cubic, poly") {
    CHECK(apply_wave(0.3, WaveType::Ramp, 1.0) == 0.3);
    CHECK(apply_wave(0.25, WaveType::Triangle, 1.0) == Approx(0.5));
    CHECK(apply_wave(0.75, WaveType::Triangle, 1.0) == Approx(0.5));
    CHECK(apply_wave(0.25, WaveType::Sine, 1.0) == Approx(1.0));
    CHECK(apply_wave(0.75, WaveType::Sine, 1.0) == Approx(0.0).margin(1e-12));
    CHECK(apply_wave(0.5, WaveType::Scallop, 1.0) == Approx(1.0));
    CHECK(apply_wave(0.25, WaveType::Cubic, 1.0) == Approx(0.15625));
    CHECK(apply_wave(0.5, WaveType::Poly, 3.0) == Approx(0.125));
}

TEST_CASE("frequency and phase: fmod(v * f + phase, 1.00001), negatives wrapped") {
    Pattern p;
    p.type = PatternType::gradient;
    p.gradient = {1.0, 0.0, 0.0};
    p.frequency = 2.0;
    p.phase = 0.25;
    const PatternEval e(p, 2);
    CHECK(e({0.2, 0, 0}) == Approx(0.65));
    CHECK(e({0.6, 0, 0}) == Approx(std::fmod(1.45, 1.00001)));
    p.frequency = -1.0;
    p.phase = 0.0;
    CHECK(PatternEval(p, 2)({0.25, 0, 0}) == Approx(0.75));
}

TEST_CASE("simple patterns: values at chosen points") {
    CHECK(value_of(PatternType::onion, {0.0, 1.5, 0.0}) == Approx(0.5));
    CHECK(value_of(PatternType::spherical, {0.0, 0.25, 0.0}) == Approx(0.75));
    CHECK(value_of(PatternType::spherical, {0.0, 2.0, 0.0}) == 0.0);
    CHECK(value_of(PatternType::cylindrical, {0.3, 9.0, 0.4}) == Approx(0.5));
    CHECK(value_of(PatternType::planar, {5.0, -0.25, 5.0}) == Approx(0.75));
    CHECK(value_of(PatternType::boxed, {0.1, -0.4, 0.2}) == Approx(0.6));
    CHECK(value_of(PatternType::radial, {0.0, 0.0, 1.0}) == Approx(0.75));
    CHECK(value_of(PatternType::radial, {1.0, 0.0, 0.0}) == Approx(1.0));  // 0.25 + 3/4 turn
    CHECK(value_of(PatternType::cubic, {-2.0, 1.0, 0.5}) == 3.0);
    CHECK(value_of(PatternType::square, {1.5, 0.0, 0.5}) == 3.0);
    CHECK(value_of(PatternType::hexagon, {0.0, 0.0, 0.0}) == 0.0);
    CHECK(value_of(PatternType::hexagon, {1.5, 0.0, 0.0}) == 2.0);
    CHECK(value_of(PatternType::brick, {1.0, 1.0, 1.0}) == 1.0);  // inside a brick
    CHECK(value_of(PatternType::brick, {1.0, -0.3, 1.0}) == 0.0);  // in the mortar layer
    const double l = (std::sin(0.5) + std::sin(1.0) + std::sin(2.0)) / 3.0;
    CHECK(value_of(PatternType::leopard, {0.5, 1.0, 2.0}) == Approx(l * l));
}

TEST_CASE("warp repeat: block number, offset and flip") {
    Pattern p;
    p.type = PatternType::gradient;
    p.gradient = {1.0, 0.0, 0.0};
    Warp w;
    w.kind = Warp::Kind::Repeat;
    w.vector = {2.0, 0.0, 0.0};
    w.offset = {0.0, 1.0, 0.0};
    w.flip = {-1.0, 1.0, 1.0};  // flip x
    p.warps.push_back(w);
    const PatternEval e(p, 2);
    const Vec3 a = e.warp({0.5, 0.0, 0.0});
    CHECK(a.x == Approx(0.5));
    const Vec3 b = e.warp({2.5, 0.0, 0.0});  // block 1 (odd): flipped, x = 2 - 0.5, y += 1
    CHECK(b.x == Approx(1.5));
    CHECK(b.y == Approx(1.0));
    const Vec3 c = e.warp({4.5, 0.0, 0.0});  // block 2: shifted only
    CHECK(c.x == Approx(0.5));
    CHECK(c.y == Approx(2.0));
}

TEST_CASE("warp black_hole pulls points towards its centre") {
    Pattern p;
    p.type = PatternType::onion;
    Warp w;
    w.kind = Warp::Kind::BlackHole;
    w.vector = {0.0, 0.0, 0.0};
    w.radius = 2.0;
    p.warps.push_back(w);
    const PatternEval e(p, 2);
    // d = 1: S = ((2 - 1) / 2)^2 = 0.25, P += S * P
    CHECK(e.warp({1.0, 0.0, 0.0}).x == Approx(1.25));
    CHECK(e.warp({3.0, 0.0, 0.0}).x == 3.0);  // outside the radius
}

TEST_CASE("warp cylindrical, spherical and planar map to (angle, height, distance)") {
    Pattern p;
    p.type = PatternType::onion;
    Warp w;
    w.kind = Warp::Kind::Cylindrical;
    w.vector = {0.0, 0.0, 1.0};
    p.warps.push_back(w);
    Vec3 r = PatternEval(p, 2).warp({0.0, 0.7, 2.0});  // +z: a quarter turn from +x
    CHECK(r.x == Approx(0.25));
    CHECK(r.y == Approx(0.7));
    CHECK(r.z == Approx(2.0));
    p.warps[0].kind = Warp::Kind::Spherical;
    r = PatternEval(p, 2).warp({0.0, 3.0, 0.0});  // the north pole
    CHECK(r.y == Approx(1.0));
    CHECK(r.z == Approx(3.0));
    p.warps[0].kind = Warp::Kind::Planar;
    p.warps[0].plane_offset = 0.5;
    r = PatternEval(p, 2).warp({0.2, 0.3, 9.0});
    CHECK(r == Vec3(0.2, 0.3, 0.5));
}

TEST_CASE("warps and transforms act in reverse of the written order") {
    // `scale 2` then `warp { repeat x*1 }`: the warp is the head, acting on the world point;
    // the transform after it.
    Pattern p;
    p.type = PatternType::gradient;
    p.gradient = {1.0, 0.0, 0.0};
    p.add_transform(Transform::scale({2.0, 2.0, 2.0}));
    Warp w;
    w.kind = Warp::Kind::Repeat;
    w.vector = {1.0, 0.0, 0.0};
    p.warps.insert(p.warps.begin(), w);
    CHECK(PatternEval(p, 2).warp({1.5, 0.0, 0.0}).x == Approx(0.25));
    // an object transform after the warp: a new head transform
    p.add_transform(Transform::translate({1.0, 0.0, 0.0}));
    CHECK(PatternEval(p, 2).warp({1.5, 0.0, 0.0}).x == Approx(0.25));
    CHECK(PatternEval(p, 2).warp({2.25, 0.0, 0.0}).x == Approx(0.125));
}

TEST_CASE("pigment_map blends whole pigments evaluated at the warped point") {
    TexturePool pool;
    Pigment p = gradient_x();
    p.map_kind = Pigment::MapKind::Pigment;
    auto a = std::make_shared<Pigment>();
    a->color = RGBFT(RGB(1.0, 0.0, 0.0));
    auto b = std::make_shared<Pigment>(checker(RGB(0.0, 1.0, 0.0), RGB(0.0, 0.0, 1.0)));
    p.pigments = {{0.0, a}, {1.0, b}};
    const RGBFT c = pool.pigment(p)->eval({0.25, 0.5, 0.5});
    CHECK(c.rgb.r == Approx(0.75));
    CHECK(c.rgb.g == Approx(0.25));
    CHECK(c.rgb.b == Approx(0.0));
}

TEST_CASE("normals: a flat pattern leaves the normal alone, slope_map shapes the gradient") {
    TexturePool pool;
    NormalPerturbation n;
    n.pattern.type = PatternType::gradient;
    n.pattern.gradient = {1.0, 0.0, 0.0};
    n.amount = 1.0;
    const NormalEval& e = *pool.normal(n);
    Vec3 nn(0.0, 1.0, 0.0);
    e.perturb(nn, {0.3, 0.0, 0.0});
    // the gradient of x through the four pyramid directions leans the normal towards -x
    CHECK(nn.x < -0.1);
    CHECK(glm::length(nn) == Approx(1.0));
    NormalPerturbation flat = n;
    flat.slope_map = {{0.0, Vec2(0.5, 0.0)}, {1.0, Vec2(0.5, 0.0)}};
    Vec3 f(0.0, 1.0, 0.0);
    pool.normal(flat)->perturb(f, {0.3, 0.0, 0.0});
    // POV-Ray's nine-digit pyramid directions sum to -1e-9 in x, not 0: a flat slope map
    // leans the normal by 2.5e-9 (-2.5 * -1e-9), as in POV-Ray.
    CHECK(f.x == Approx(2.5e-9).margin(1e-12));
    CHECK(f.y == Approx(1.0));
}

TEST_CASE("average: the weighted mean of the pigment_map's entries") {
    TexturePool pool;
    Pigment p;
    p.pattern.type = PatternType::average;
    p.pattern.frequency = 0.0;
    p.map_kind = Pigment::MapKind::Pigment;
    auto red = std::make_shared<Pigment>();
    red->color = RGBFT(RGB(1.0, 0.0, 0.0));
    auto blue = std::make_shared<Pigment>();
    blue->color = RGBFT(RGB(0.0, 0.0, 1.0), 0.0, 0.5);
    p.pigments = {{1.0, red}, {3.0, blue}};
    const RGBFT c = pool.pigment(p)->eval({0.3, 0.2, 0.1});
    CHECK(c.rgb.r == Approx(0.25));
    CHECK(c.rgb.b == Approx(0.75));
    CHECK(c.transmit == Approx(0.375));
}
