// TrueType reading (values read from the font files with an independent table dump) and the
// glyph prism: inside test, crossings and spans on hand-made and real glyphs.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "scene/font.hpp"
#include "skip.hpp"
#include "tracer/geometry/text.hpp"

using namespace pov;
using namespace pov::trace;

namespace {
const char* kFontDir = "/usr/share/povray-3.7/include";
bool read_font(const char* name, std::vector<std::uint8_t>& out) {
    std::ifstream in(std::filesystem::path(kFontDir) / name, std::ios::binary);
    if (!in) return false;
    out.assign(std::istreambuf_iterator<char>(in), {});
    return true;
}
// A 1 x 1 square with a 0.5 x 0.5 square hole, as a font would give it (outer clockwise,
// inner counter-clockwise; even-odd does not care).
std::shared_ptr<const font::GlyphOutline> square_with_hole() {
    auto g = std::make_shared<font::GlyphOutline>();
    auto line = [&](Vec2 a, Vec2 b) { g->segments.push_back({a, b, b, false}); };
    line({0, 0}, {0, 1}); line({0, 1}, {1, 1}); line({1, 1}, {1, 0}); line({1, 0}, {0, 0});
    line({0.25, 0.25}, {0.75, 0.25}); line({0.75, 0.25}, {0.75, 0.75});
    line({0.75, 0.75}, {0.25, 0.75}); line({0.25, 0.75}, {0.25, 0.25});
    g->contours = 2;
    return g;
}
}  // namespace

TEST_CASE("timrom.ttf tables as POV-Ray reads them", "[geometry][text]") {
    std::vector<std::uint8_t> bytes;
    if (!read_font("timrom.ttf", bytes)) return test_support::skip_test("POV-Ray's timrom.ttf not installed");
    const font::Font f(bytes, false);
    CHECK(f.units_per_em() == 1000);
    CHECK(f.glyph_count() == 144);
    // the Macintosh (platform 1) format-0 cmap comes first for ASCII strings
    CHECK(f.glyph_index('A') == 34);
    CHECK(f.glyph_index('V') == 55);
    CHECK(f.glyph_index('~') == 95);
    CHECK(f.advance(34) == 750);
    CHECK(f.lsb(34) == 6);
    CHECK(f.kerning(34, 55) == std::pair<int, int>(-187, 0));
    CHECK(f.kerning(55, 34).first > -1000);  // clamped below by -unitsPerEm
    const auto a = f.outline(34, 'A');
    CHECK(a.contours == 2);
    CHECK(a.xmin == 6);
    CHECK(a.xmax >= 736);  // header 736, widened by the off-curve points as POV-Ray does
    CHECK(a.ymin == 0);
    CHECK(a.ymax == 696);
    CHECK(!a.segments.empty());
    // closed contours: every segment starts where one ends
    for (const auto& s : a.segments) {
        bool joined = false;
        for (const auto& r : a.segments) joined = joined || r.p2 == s.p0;
        CHECK(joined);
    }
    // a space has no outline (POV-Ray reads none)
    CHECK(f.outline(f.glyph_index(' '), ' ').segments.empty());

    SECTION("layout of \"AV\": first glyph at x = 0, then advance, bearing and kerning") {
        const auto g = font::layout(f, U"AV", Vec3(0.0));
        REQUIRE(g.size() == 2);
        CHECK(g[0].offset.x == Approx(-0.006));
        CHECK(g[1].offset.x == Approx(0.744 - 0.187));
        const auto h = font::layout(f, U"AV", Vec3(0.1, 0.2, 0.3));
        CHECK(h[1].offset.x == Approx(0.744 - 0.187 + 0.1));
        CHECK(h[1].offset.y == Approx(0.2));
        CHECK(h[1].offset.z == 0.0);  // POV-Ray never moves a glyph in z
    }
}

TEST_CASE("every shipped font loads and lays out its printable ASCII", "[geometry][text]") {
    for (const char* name : {"timrom.ttf", "cyrvetic.ttf", "crystal.ttf", "povlogo.ttf"}) {
        std::vector<std::uint8_t> bytes;
        if (!read_font(name, bytes)) return test_support::skip_test("POV-Ray's fonts not installed");
        const font::Font f(bytes, false);
        std::u32string all;
        for (char32_t c = 32; c < 127; ++c) all += c;
        const auto g = font::layout(f, all, Vec3(0.0));
        CHECK(g.size() == all.size());
        for (std::size_t i = 1; i < g.size(); ++i) CHECK(std::isfinite(g[i].offset.x));
    }
}

TEST_CASE("corrupt fonts are errors, never crashes", "[geometry][text]") {
    std::vector<std::uint8_t> bytes;
    CHECK_THROWS_AS(font::Font(bytes, false), font::FontError);
    bytes.assign(64, 0);
    CHECK_THROWS_AS(font::Font(bytes, false), font::FontError);
    if (!read_font("timrom.ttf", bytes)) return test_support::skip_test("POV-Ray's timrom.ttf not installed");
    // truncations and byte flips anywhere: a FontError or a valid layout
    for (std::size_t cut : {std::size_t(12), std::size_t(200), bytes.size() / 2, bytes.size() - 7}) {
        std::vector<std::uint8_t> t(bytes.begin(), bytes.begin() + std::ptrdiff_t(cut));
        try {
            const font::Font f(t, false);
            (void)font::layout(f, U"Hello World", Vec3(0.0));
        } catch (const font::FontError&) {
        }
    }
    std::uint32_t seed = 12345;
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<std::uint8_t> t = bytes;
        for (int k = 0; k < 8; ++k) {
            seed = seed * 1664525u + 1013904223u;
            t[(seed >> 8) % t.size()] = std::uint8_t(seed >> 24);
        }
        try {
            const font::Font f(t, false);
            (void)font::layout(f, U"AVWay!", Vec3(0.0));
        } catch (const font::FontError&) {
        }
    }
}

TEST_CASE("glyph prism: inside, caps and walls", "[geometry][text]") {
    const GlyphGeometry g = make_glyph(square_with_hole(), 0.5);
    CHECK(glyph_inside(g, Vec3(0.1, 0.1, 0.25)));
    CHECK_FALSE(glyph_inside(g, Vec3(0.5, 0.5, 0.25)));  // the hole
    CHECK_FALSE(glyph_inside(g, Vec3(0.1, 0.1, 0.6)));
    CHECK(glyph_inside(g, Vec3(0.1, 0.1, 0.5)));  // inclusive in z
    // on the horizontal line through vertices: half-open rule, no double counting
    CHECK(glyph_inside_2d(*g.outline, 0.1, 0.25));
    CHECK(glyph_inside_2d(*g.outline, 0.1, 0.0));
    CHECK_FALSE(glyph_inside_2d(*g.outline, -0.1, 0.25));

    std::vector<GlyphSpan> s;
    // along z through the solid part: front cap to back cap
    glyph_spans(g, Vec3(0.1, 0.5, -1.0), Vec3(0, 0, 1), s);
    REQUIRE(s.size() == 1);
    CHECK(s[0].a.t == Approx(1.0));
    CHECK(s[0].a.part == 0);
    CHECK(s[0].b.t == Approx(1.5));
    CHECK(s[0].b.part == 1);
    CHECK(glyph_normal(g, Vec3(0.1, 0.5, 0.0), 0) == Vec3(0, 0, -1));
    // along z through the hole: nothing
    glyph_spans(g, Vec3(0.5, 0.5, -1.0), Vec3(0, 0, 1), s);
    CHECK(s.empty());
    // along x at mid depth through the hole: two spans, walls at 0, 0.25, 0.75, 1
    glyph_spans(g, Vec3(-1.0, 0.5, 0.25), Vec3(2, 0, 0), s);
    REQUIRE(s.size() == 2);
    CHECK(s[0].a.t == Approx(0.5));
    CHECK(s[0].b.t == Approx(0.625));
    CHECK(s[1].a.t == Approx(0.875));
    CHECK(s[1].b.t == Approx(1.0));
    // outward normals
    const Vec3 n0 = glyph_normal(g, Vec3(0.0, 0.5, 0.25), s[0].a.part);
    CHECK(n0.x < 0.0);
    const Vec3 n1 = glyph_normal(g, Vec3(0.25, 0.5, 0.25), s[0].b.part);
    CHECK(n1.x > 0.0);
    const Vec3 n2 = glyph_normal(g, Vec3(0.75, 0.5, 0.25), s[1].a.part);
    CHECK(n2.x < 0.0);
    // a ray exactly along the outer wall's vertex row (y = 0) still balances
    glyph_spans(g, Vec3(-1.0, 0.25, 0.25), Vec3(1, 0, 0), s);
    for (const auto& sp : s) CHECK(sp.a.t < sp.b.t);
    // a slanted ray entering through the front cap and leaving through a wall
    glyph_spans(g, Vec3(0.1, 0.5, -0.1), Vec3(-0.1, 0, 0.5), s);
    REQUIRE(s.size() == 1);
    CHECK(s[0].a.part == 0);
    CHECK(s[0].a.t == Approx(0.2));
    CHECK(s[0].b.t == Approx(1.0));
    CHECK(s[0].b.part >= 2);
}

TEST_CASE("curved walls: crossings lie on the curve, no speckle gaps", "[geometry][text]") {
    std::vector<std::uint8_t> bytes;
    if (!read_font("timrom.ttf", bytes)) return test_support::skip_test("POV-Ray's timrom.ttf not installed");
    const font::Font f(bytes, false);
    auto o = std::make_shared<const font::GlyphOutline>(f.outline(f.glyph_index('O'), 'O'));
    const GlyphGeometry g = make_glyph(o, 0.2);
    std::vector<GlyphSpan> s;
    // horizontal rays across the O at many heights: two spans (left and right stroke) or one
    // near the top and bottom, every span end on the outline
    int rays = 0, two = 0;
    for (double y = 0.05; y < 0.65; y += 0.001) {
        glyph_spans(g, Vec3(-1.0, y, 0.1), Vec3(1, 0, 0), s);
        ++rays;
        CHECK((s.size() == 1 || s.size() == 2));
        if (s.size() == 2) ++two;
        for (const auto& sp : s) {
            CHECK(sp.a.t < sp.b.t);
            CHECK(glyph_inside(g, Vec3(-1.0 + 0.5 * (sp.a.t + sp.b.t), y, 0.1)));
            CHECK_FALSE(glyph_inside(g, Vec3(-1.0 + sp.a.t - 1e-7, y, 0.1)));
            CHECK_FALSE(glyph_inside(g, Vec3(-1.0 + sp.b.t + 1e-7, y, 0.1)));
        }
    }
    CHECK(two > rays / 2);
}

TEST_CASE("glyph prism: every line from an inside point has a span around it", "[geometry][text]") {
    auto o = std::make_shared<font::GlyphOutline>();
    o->segments.push_back({Vec2(-1, 0), Vec2(0, 1), Vec2(1, 0), true});
    o->segments.push_back({Vec2(1, 0), Vec2(0, -1), Vec2(-1, 0), true});
    const GlyphGeometry g = make_glyph(o, 2.0);
    std::uint32_t seed = 7;
    auto rnd = [&] {
        seed = seed * 1664525u + 1013904223u;
        return (seed >> 8) / double(1u << 24);
    };
    int bad = 0, n = 0;
    for (int i = 0; i < 20000; ++i) {
        const Vec3 p(2 * rnd() - 1, rnd() - 0.5, 2 * rnd());
        if (!glyph_inside(g, p)) continue;
        const Vec3 d(2 * rnd() - 1, 2 * rnd() - 1, 2 * rnd() - 1);
        std::vector<GlyphSpan> s;
        glyph_spans(g, p, d, s);
        ++n;
        bool ok = false;
        for (const auto& sp : s) ok = ok || (sp.a.t < 0.0 && sp.b.t > 0.0);
        if (!ok) {
            if (bad < 3) WARN("p " << p.x << " " << p.y << " " << p.z << " d " << d.x << " " << d.y << " " << d.z << " spans " << s.size());
            ++bad;
        }
    }
    CHECK(n > 5000);
    CHECK(bad == 0);
}
