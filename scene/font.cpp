// TrueType reader: the tables and the rules POV-Ray 3.7 uses (source/backend/shape/truetype.cpp:
// ProcessFontFile, ProcessCharMap, ProcessFormat{0,4,6}Glyph, ExtractGlyphOutline,
// ConvertOutlineToGlyph, ProcessKernTable, ProcessNewTTF). Every read is bounds-checked: a
// corrupt font is a FontError, never a read outside the file.
#include "scene/font.hpp"

#include <algorithm>
#include <cstring>

namespace pov::font {
namespace {

struct Reader {
    const std::vector<std::uint8_t>& b;
    std::size_t pos = 0;
    void need(std::size_t n) const {
        if (pos > b.size() || b.size() - pos < n) throw FontError("cannot read TrueType font file (truncated or corrupt)");
    }
    void seek(std::size_t p) { pos = p; }
    std::uint8_t u8() { need(1); return b[pos++]; }
    std::uint16_t u16() { need(2); std::uint16_t v = std::uint16_t(b[pos] << 8 | b[pos + 1]); pos += 2; return v; }
    std::int16_t s16() { return std::int16_t(u16()); }
    std::uint32_t u32() {
        need(4);
        std::uint32_t v = std::uint32_t(b[pos]) << 24 | std::uint32_t(b[pos + 1]) << 16 | std::uint32_t(b[pos + 2]) << 8 | b[pos + 3];
        pos += 4;
        return v;
    }
    bool tag(const char* t) { need(4); bool eq = std::memcmp(&b[pos], t, 4) == 0; return eq; }
};

// Simple-glyph flags and composite flags (TrueType spec).
constexpr std::uint8_t kOnCurve = 1, kXShort = 2, kYShort = 4, kRepeat = 8, kXSame = 16, kYSame = 32;
constexpr std::uint16_t kArgsWords = 1, kArgsXY = 2, kHaveScale = 8, kMore = 32, kXYScale = 64, kTwoByTwo = 128,
                        kUseMyMetrics = 512;
constexpr int kMaxCompositeDepth = 16;

}  // namespace

Font::Font(std::vector<std::uint8_t> bytes, bool utf8) : b_(std::move(bytes)) {
    if (utf8) {
        const int p[4] = {0, 3, 1, 3};
        std::copy(p, p + 4, platform_);
    }
    Reader r{b_};
    if (r.tag("ttcf")) {  // a collection: its first font
        r.pos += 4;
        r.u32();
        r.u32();
        r.seek(r.u32());
    }
    r.u32();  // sfnt version
    const unsigned ntables = r.u16();
    r.pos += 6;
    std::uint32_t head = 0, loca = 0, maxp = 0, kern = 0, hhea = 0, hmtx = 0;
    for (unsigned i = 0; i < ntables && i < 40; ++i) {  // POV-Ray reads at most 40 entries
        const std::size_t at = r.pos;
        r.pos += 8;
        const std::uint32_t off = r.u32();
        r.u32();
        Reader t{b_, at};
        if (t.tag("cmap")) cmap_ = off;
        else if (t.tag("glyf")) glyf_ = off;
        else if (t.tag("head")) head = off;
        else if (t.tag("loca")) loca = off;
        else if (t.tag("maxp")) maxp = off;
        else if (t.tag("kern")) kern = off;
        else if (t.tag("hhea")) hhea = off;
        else if (t.tag("hmtx")) hmtx = off;
    }
    if (!cmap_ || !glyf_ || !head || !loca || !maxp || !hhea || !hmtx)
        throw FontError("invalid TrueType font headers (a required table is missing)");
    r.seek(head + 18);
    units_per_em_ = r.u16();
    r.seek(head + 12);
    if (r.u32() != 0x5F0F3CF5u) throw FontError("cannot read TrueType font (bad 'head' magic number)");
    r.seek(head + 50);
    loca_format_ = r.s16();
    if ((loca_format_ != 0 && loca_format_ != 1) || units_per_em_ < 16 || units_per_em_ > 16384)
        throw FontError("invalid TrueType font data (units per em or loca format)");
    r.seek(maxp + 4);
    num_glyphs_ = r.u16();
    if (num_glyphs_ == 0) throw FontError("invalid TrueType font data (no glyphs)");
    r.seek(loca);
    loca_.resize(num_glyphs_ + 1);
    for (unsigned i = 0; i <= num_glyphs_; ++i) loca_[i] = loca_format_ == 0 ? std::uint32_t(r.u16()) << 1 : r.u32();
    r.seek(hhea + 34);
    const unsigned nmetrics = r.u16();
    if (nmetrics == 0) throw FontError("invalid TrueType font data (no horizontal metrics)");
    r.seek(hmtx);
    aw_.resize(num_glyphs_);
    lsb_.resize(num_glyphs_);
    std::uint16_t last = 0;
    for (unsigned i = 0; i < num_glyphs_; ++i) {
        if (i < nmetrics) last = r.u16();
        aw_[i] = last;
        lsb_[i] = r.s16();
    }
    if (kern) {
        r.seek(kern + 2);
        const unsigned n = r.u16();
        for (unsigned i = 0; i < n; ++i) {
            KernTable k;
            r.u16();
            const unsigned length = r.u16();
            k.coverage = r.u16();
            if ((k.coverage >> 8) == 0) {
                const unsigned np = r.u16();
                r.pos += 6;
                r.need(std::size_t(np) * 6);
                k.pairs.reserve(np);
                for (unsigned j = 0; j < np; ++j) {
                    KernPair p;
                    p.left = r.u16();
                    p.right = r.u16();
                    p.value = r.s16();
                    k.pairs.push_back(p);
                }
            } else {
                r.pos += length >= 6 ? length - 6 : 0;
            }
            kern_.push_back(std::move(k));
        }
    }
}

unsigned Font::glyph_index(std::uint32_t ch) const {
    Reader r{b_, cmap_ + 2u};
    const unsigned count = r.u16();
    const std::size_t first = r.pos;
    for (int j = 0; j < 4; ++j) {
        r.seek(first);
        for (unsigned i = 0; i < count; ++i) {
            const unsigned platform = r.u16();
            r.u16();  // POV-Ray compares the platform only, not the encoding
            const std::uint32_t off = r.u32();
            if (int(platform) != platform_[j]) continue;
            Reader t{b_, std::size_t(cmap_) + off};
            const unsigned format = t.u16();
            t.u16();
            t.u16();
            if (format == 0) {
                t.pos += ch;
                return t.u8();
            }
            if (format == 4) {
                const unsigned segs = t.u16() >> 1;
                t.pos += 6;
                const std::size_t ends = t.pos, starts = ends + 2 * segs + 2, deltas = starts + 2 * segs,
                                  ranges = deltas + 2 * segs;
                t.seek(ranges);
                t.need(2 * std::size_t(segs));
                std::uint32_t c = ch;
                for (int pass = 0; pass < 2; ++pass) {
                    unsigned g = 0;
                    for (unsigned s = 0; s < segs; ++s) {
                        t.seek(ends + 2 * s);
                        if (c > t.u16()) continue;
                        t.seek(starts + 2 * s);
                        const unsigned start = t.u16();
                        if (c >= start) {
                            t.seek(deltas + 2 * s);
                            const unsigned delta = t.u16();
                            t.seek(ranges + 2 * s);
                            const unsigned range = t.u16();
                            if (range == 0) {
                                g = (c + delta) & 0xFFFFu;
                            } else {
                                t.seek(ranges + 2 * s + range + 2 * (c - start));
                                g = t.u16();
                                if (g != 0) g = (g + delta) & 0xFFFFu;
                            }
                        }
                        break;
                    }
                    // symbol fonts map 0x00-0xFF at 0xF000-0xF0FF
                    if (g != 0 || c >= 0x100) return g;
                    c += 0xF000;
                }
                return 0;
            }
            if (format == 6) {
                const unsigned firstc = t.u16(), n = t.u16();
                if (ch < firstc || ch >= firstc + n) return 0;
                t.pos += 2 * std::size_t(ch - firstc);
                return t.u16();
            }
        }
    }
    return 0;
}

int Font::advance(unsigned g) const { return g < num_glyphs_ ? aw_[g] : 0; }
int Font::lsb(unsigned g) const { return g < num_glyphs_ ? lsb_[g] : 0; }

std::pair<int, int> Font::kerning(unsigned left, unsigned right) const {
    // As POV-Ray: the coverage bits of the first subtable decide for every subtable.
    int kx = 0, ky = 0, minx = -int(units_per_em_), miny = -int(units_per_em_);
    if (kern_.empty()) return {0, 0};
    const std::uint16_t coverage = kern_[0].coverage;
    constexpr std::uint16_t kHorizontal = 1, kMinimum = 2, kCross = 4, kOverride = 8;
    for (const KernTable& t : kern_) {
        if (!(coverage & kHorizontal)) continue;
        for (const KernPair& p : t.pairs) {
            if (p.left == left && p.right == right) {
                if (coverage & kMinimum) {
                    (coverage & kCross ? miny : minx) = p.value;
                } else if (coverage & kCross) {
                    if (std::uint16_t(p.value) == 0x8000u) ky = 0;
                    else ky = coverage & kOverride ? p.value : ky + p.value;
                } else {
                    kx = coverage & kOverride ? p.value : kx + p.value;
                }
                break;
            }
            if (p.left > left) break;
        }
    }
    return {std::max(kx, minx), std::max(ky, miny)};
}

// The points, on-curve flags and contour ends of one glyph in em units, composites expanded
// into their parts (ExtractGlyphOutline).
void Font::outline_into(unsigned index, std::uint32_t ch, int depth, GlyphOutline& g, std::vector<Vec2>& pts,
                        std::vector<std::uint8_t>& flags, std::vector<int>& ends) const {
    if (index >= num_glyphs_) throw FontError("corrupt TrueType font (glyph index " + std::to_string(index) + " out of range)");
    if (depth > kMaxCompositeDepth) throw FontError("corrupt TrueType font (composite glyphs nested too deeply)");
    if (ch == ' ') return;  // POV-Ray reads no outline for a space
    if (loca_[index] == loca_[index + 1] && index + 1 <= num_glyphs_) {
        // an empty glyph: POV-Ray still reads a header there (the next glyph's); its contour
        // count then decides. Reading it keeps the box POV-Ray uses.
    }
    Reader r{b_, std::size_t(glyf_) + loca_[index]};
    const int nc = r.s16();
    g.xmin = r.s16();
    g.ymin = r.s16();
    g.xmax = r.s16();
    g.ymax = r.s16();
    const double upem = units_per_em_;
    if (nc > 0) {
        const std::size_t base = pts.size();
        std::vector<int> e(static_cast<std::size_t>(nc));
        for (int i = 0; i < nc; ++i) e[std::size_t(i)] = r.u16();
        for (int i = 1; i < nc; ++i)
            if (e[std::size_t(i)] < e[std::size_t(i - 1)]) throw FontError("corrupt TrueType font (contour ends not increasing)");
        const unsigned ninstr = r.u16();
        r.pos += ninstr;
        const std::size_t n = std::size_t(e.back()) + 1;
        std::vector<std::uint8_t> f(n);
        for (std::size_t i = 0; i < n; ++i) {
            f[i] = r.u8();
            if (f[i] & kRepeat) {
                unsigned rep = r.u8();
                for (; rep > 0 && i + 1 < n; --rep, ++i) f[i + 1] = f[i];
            }
        }
        std::vector<int> xs(n), ys(n);
        int coord = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (f[i] & kXShort) coord += f[i] & kXSame ? r.u8() : -int(r.u8());
            else if (!(f[i] & kXSame)) coord += r.s16();
            g.xmax = std::max(g.xmax, coord);
            g.xmin = std::min(g.xmin, coord);
            xs[i] = coord;
        }
        coord = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (f[i] & kYShort) coord += f[i] & kYSame ? r.u8() : -int(r.u8());
            else if (!(f[i] & kYSame)) coord += r.s16();
            g.ymax = std::max(g.ymax, coord);
            g.ymin = std::min(g.ymin, coord);
            ys[i] = coord;
        }
        for (std::size_t i = 0; i < n; ++i) {
            pts.push_back(Vec2(xs[i] / upem, ys[i] / upem));
            flags.push_back(f[i]);
        }
        for (int x : e) ends.push_back(int(base) + x);
        g.contours += nc;
    } else if (nc < 0) {
        std::uint16_t fl = 0;
        do {
            fl = r.u16();
            const unsigned sub = r.u16();
            int a1, a2;
            if (fl & kArgsWords) {
                a1 = r.s16();
                a2 = r.s16();
            } else {
                const unsigned v = r.u16();  // POV-Ray reads the bytes unsigned
                a1 = int(v >> 8);
                a2 = int(v & 0xFF);
            }
            double xs = 1, ys = 1, s01 = 0, s10 = 0;
            if (fl & kHaveScale) {
                xs = ys = r.s16() / 16384.0;
            } else if (fl & kXYScale) {
                xs = r.s16() / 16384.0;
                ys = r.s16() / 16384.0;
            } else if (fl & kTwoByTwo) {
                xs = r.s16() / 16384.0;
                s01 = r.s16() / 16384.0;
                s10 = r.s16() / 16384.0;
                ys = r.s16() / 16384.0;
            }
            if (!(fl & kArgsXY)) continue;  // point-matched parts: POV-Ray skips them
            if (fl & kUseMyMetrics) g.metrics = sub;
            GlyphOutline part;
            std::vector<Vec2> sp;
            std::vector<std::uint8_t> sf;
            std::vector<int> se;
            outline_into(sub, ch, depth + 1, part, sp, sf, se);
            if (part.contours == 0) continue;
            const std::size_t base = pts.size();
            for (int x : se) ends.push_back(int(base) + x);
            const double xo = a1 / upem, yo = a2 / upem;
            for (std::size_t i = 0; i < sp.size(); ++i) {
                const Vec2 q(xs * sp[i].x + s01 * sp[i].y + xo, s10 * sp[i].x + ys * sp[i].y + yo);
                pts.push_back(q);
                flags.push_back(sf[i]);
                // POV-Ray widens the font-unit box with em-unit coordinates, stored as integers
                if (q.x < g.xmin) g.xmin = int(q.x);
                if (q.x > g.xmax) g.xmax = int(q.x);
                if (q.y < g.ymin) g.ymin = int(q.y);
                if (q.y > g.ymax) g.ymax = int(q.y);
            }
            g.contours += part.contours;
        } while (fl & kMore);
    }
}

GlyphOutline Font::outline(unsigned index, std::uint32_t ch) const {
    GlyphOutline g;
    g.metrics = index;
    g.units_per_em = units_per_em_;
    std::vector<Vec2> pts;
    std::vector<std::uint8_t> flags;
    std::vector<int> ends;
    outline_into(index, ch, 0, g, pts, flags, ends);
    if (g.metrics >= num_glyphs_) g.metrics = index;
    // Contours into segments as POV-Ray walks them (Inside_Glyph / GlyphIntersect): from
    // point 0, an on-curve point ends a line, an off-curve one is a control point whose curve
    // ends at the next point (the midpoint if that is off-curve too; point 0 at the end).
    int start = 0;
    for (int end : ends) {
        const int n = end - start + 1;
        if (n <= 0) continue;
        auto P = [&](int j) { return pts[std::size_t(start + (j == n ? 0 : j))]; };
        auto on = [&](int j) { return (flags[std::size_t(start + (j == n ? 0 : j))] & kOnCurve) != 0; };
        Vec2 p0 = P(0);
        for (int j = 1; j <= n; ++j) {
            const Vec2 p1 = P(j);
            if (on(j)) {
                if (p1 != p0) g.segments.push_back(Segment{p0, p1, p1, false});
                p0 = p1;
            } else {
                Vec2 p2;
                if (j == n) p2 = P(0);
                else {
                    p2 = P(j + 1);
                    if (!on(j + 1)) p2 = 0.5 * (p1 + p2);
                }
                g.segments.push_back(Segment{p0, p1, p2, true});
                p0 = p2;
            }
        }
        start = end + 1;
    }
    return g;
}

std::vector<PlacedGlyph> layout(const Font& f, const std::u32string& text, const Vec3& offset) {
    std::vector<PlacedGlyph> out;
    std::vector<std::pair<std::uint32_t, std::shared_ptr<const GlyphOutline>>> cache;
    const double fu = 1.0 / f.units_per_em();
    Vec3 total(0.0);
    unsigned last = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const std::uint32_t ch = text[i];
        const unsigned index = f.glyph_index(ch);
        std::shared_ptr<const GlyphOutline> g;
        for (auto& [c, o] : cache)
            if (c == ch) g = o;
        if (!g) {
            g = std::make_shared<const GlyphOutline>(f.outline(index, ch));
            cache.emplace_back(ch, g);
        }
        PlacedGlyph p{g, Vec3(0.0)};
        const unsigned m = g->metrics;
        if (i == 0) {
            p.offset = Vec3(-g->xmin * fu, 0.0, 0.0);
            total = Vec3((f.advance(m) - f.lsb(m)) * fu, 0.0, 0.0);
        } else {
            const auto [kx, ky] = f.kerning(last, m);
            // POV-Ray places the glyph in x and y only: the offset's z never moves a glyph
            p.offset = Vec3(total.x + (f.lsb(m) - g->xmin + kx) * fu, total.y + ky * fu, 0.0);
            total.x += (f.advance(m) + kx) * fu;
        }
        total += offset;
        out.push_back(p);
        last = index;
    }
    return out;
}

const char* internal_font_name(int n) {
    switch (n) {
        case 1: return "timrom.ttf";
        case 2: return "cyrvetic.ttf";
        case 3: return "crystal.ttf";
        default: return "povlogo.ttf";
    }
}

}  // namespace pov::font
