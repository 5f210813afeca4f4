#pragma once
// TrueType fonts for the `text` object, read table by table as POV-Ray 3.7 reads them
// (source/backend/shape/truetype.cpp), so that glyph choice, outlines and spacing are
// POV-Ray's: cmap formats 0, 4 and 6 chosen by platform in POV-Ray's order of preference,
// glyf outlines (simple and composite), head, hhea, hmtx, loca, maxp and format-0 kern.
// Nothing is hinted or rounded: outlines stay in font units divided by unitsPerEm.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/math.hpp"

namespace pov::font {

// A corrupt or truncated font (the message names what could not be read).
struct FontError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// One piece of a closed contour, in em units: a line p0-p2 (curve = false, p1 unused) or
// a quadratic Bezier p0, p1 (control), p2.
struct Segment {
    Vec2 p0, p1, p2;
    bool curve = false;
};

// A glyph's outline as POV-Ray builds it. The box is in font units, kept as POV-Ray keeps
// it: the glyf header's box widened by the points (for composite glyphs POV-Ray compares
// em-unit points with the font-unit box and truncates them to integers; reproduced).
struct GlyphOutline {
    std::vector<Segment> segments;  // all contours; a glyph is inside by the even-odd rule
    int contours = 0;
    int xmin = 0, ymin = 0, xmax = 0, ymax = 0;
    unsigned metrics = 0;  // the glyph whose hmtx entry spaces this one (USE_MY_METRICS)
    double units_per_em = 2048.0;
};

class Font {
public:
    // Reads the tables; throws FontError when a required one is missing or broken.
    // `utf8`: the scene's charset is utf8 (global_settings { charset utf8 }), which changes
    // the preferred cmap platforms as in POV-Ray.
    Font(std::vector<std::uint8_t> bytes, bool utf8);

    unsigned units_per_em() const { return units_per_em_; }
    unsigned glyph_count() const { return num_glyphs_; }
    // The glyph index of a character code through the first cmap of a preferred platform
    // (0: not in the font, POV-Ray then draws glyph 0, the font's "missing" box).
    unsigned glyph_index(std::uint32_t ch) const;
    // The outline of glyph `index` drawn for character `ch` (a space has no outline).
    GlyphOutline outline(unsigned index, std::uint32_t ch) const;
    int advance(unsigned glyph) const;  // hmtx advance width, font units
    int lsb(unsigned glyph) const;      // hmtx left side bearing, font units
    // Horizontal kerning of the pair as POV-Ray applies it: {x, y} in font units.
    std::pair<int, int> kerning(unsigned left, unsigned right_metrics) const;

private:
    struct KernPair { std::uint16_t left, right; std::int16_t value; };
    struct KernTable { std::uint16_t coverage = 0; std::vector<KernPair> pairs; };
    void outline_into(unsigned index, std::uint32_t ch, int depth, GlyphOutline& g,
                      std::vector<Vec2>& pts, std::vector<std::uint8_t>& flags,
                      std::vector<int>& ends) const;

    std::vector<std::uint8_t> b_;
    std::uint32_t cmap_ = 0, glyf_ = 0;
    unsigned units_per_em_ = 0, num_glyphs_ = 0;
    int loca_format_ = 0;
    std::vector<std::uint32_t> loca_;
    std::vector<std::uint16_t> aw_;
    std::vector<std::int16_t> lsb_;
    std::vector<KernTable> kern_;
    int platform_[4] = {1, 3, 0, 3};
};

// A glyph placed in the string: its outline translated by `offset` (em units).
struct PlacedGlyph {
    std::shared_ptr<const GlyphOutline> outline;
    Vec3 offset{0.0};
};

// POV-Ray's layout of `text` (ProcessNewTTF): the first glyph moved to start at x = 0,
// then pen advances from hmtx and kern, plus `offset` after every character.
std::vector<PlacedGlyph> layout(const Font& f, const std::u32string& text, const Vec3& offset);

// The font file of `internal N` (POV-Ray 3.7 base/fileinputoutput.cpp, Internal_Font_File).
const char* internal_font_name(int n);

}  // namespace pov::font
