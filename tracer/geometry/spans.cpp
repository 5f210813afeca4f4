#include "tracer/geometry/spans.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pov::trace {

bool in_spans(const SpanList& s, double t) {
    for (const Span& sp : s) {
        if (t < sp.t0) return false;
        if (t <= sp.t1) return true;
    }
    return false;
}

void complement(Hits& h) {
    SpanList out;
    double prev = -kInf;
    Boundary prev_b;  // null surface for the -inf end
    for (const Span& s : h.spans) {
        if (s.t0 > prev) {
            Boundary b = s.b0;
            b.flip = !b.flip;
            out.push_back(Span{prev, s.t0, prev_b, b});
        }
        prev = s.t1;
        prev_b = s.b1;
        prev_b.flip = !prev_b.flip;
    }
    if (prev < kInf) out.push_back(Span{prev, kInf, prev_b, Boundary{}});
    h.spans = std::move(out);
    if (!h.sheets.empty()) {
        SheetList kept;
        for (const Sheet& sh : h.sheets)
            if (!sh.inner) kept.push_back(sh);
        h.sheets = std::move(kept);
    }
}

namespace {

// Equal ends (this also matches an infinity with itself), or finite ends within
// kCoincide * max(1, |a|, |b|); an infinite end never coincides with another value. The
// same answers as an isinf guard plus std::max({...}) with fewer branches: the sweep
// calls this for every pair of ends it compares.
inline bool coincident(double a, double b) {
    if (a == b) return true;
    const double m = std::max(std::abs(a), std::abs(b));
    return m < kInf && std::abs(b - a) <= kCoincide * std::max(1.0, m);
}

// Walks the ends of a span list in order: even index = entry, odd = exit.
struct SpanEnds {
    const Span* s;
    std::size_t n2;
    std::size_t k = 0;
    explicit SpanEnds(const SpanList& l) : s(l.data()), n2(2 * l.size()) {}
    bool done() const { return k >= n2; }
    double t() const { return (k & 1) ? s[k >> 1].t1 : s[k >> 1].t0; }
    bool exit() const { return (k & 1) != 0; }
    Boundary b() const { return (k & 1) ? s[k >> 1].b1 : s[k >> 1].b0; }
    void next() { ++k; }
};

Boundary flipped(Boundary b) {
    b.flip = !b.flip;
    return b;
}

// Walks the ends of complement(l) without building it: its spans are made one at a time
// exactly as complement() makes them (the gap before l[i] only if l[i].t0 is above the
// previous exit, the last gap only if the last exit is finite).
struct ComplementEnds {
    const Span* s;
    std::size_t n;
    std::size_t j = 0;  // the gap in use ends at s[j].t0 (j == n: at +inf)
    bool at_exit = false, fin = false;
    double lo = -kInf, hi = kInf;
    Boundary blo, bhi;
    explicit ComplementEnds(const SpanList& l) : s(l.data()), n(l.size()) { seek(0, -kInf, Boundary{}); }
    // The first gap from s[i] on that starts at prev (with surface prev_b).
    void seek(std::size_t i, double prev, Boundary prev_b) {
        at_exit = false;
        lo = prev;
        blo = prev_b;
        for (; i < n; ++i) {
            if (s[i].t0 > lo) {
                j = i;
                hi = s[i].t0;
                bhi = flipped(s[i].b0);
                return;
            }
            lo = s[i].t1;
            blo = flipped(s[i].b1);
        }
        j = n;
        fin = !(lo < kInf);
        hi = kInf;
        bhi = Boundary{};
    }
    bool done() const { return fin; }
    double t() const { return at_exit ? hi : lo; }
    bool exit() const { return at_exit; }
    Boundary b() const { return at_exit ? bhi : blo; }
    void next() {
        if (!at_exit) at_exit = true;
        else if (j < n) seek(j + 1, s[j].t1, flipped(s[j].b1));
        else fin = true;
    }
};

}  // namespace

bool spans_settled(const SpanList& s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (coincident(s[i].t0, s[i].t1)) return false;
        if (i > 0 && coincident(s[i - 1].t1, s[i].t0)) return false;
    }
    return true;
}

namespace {

// The sweep behind every binary operator; see the coincidence rule in spans.hpp.
template <class EA, class EB>
void sweep(EA ea, EB eb, bool intersect, bool hide_b, SpanList& out) {
    out.clear();
    bool in_a = false, in_b = false, in_r = false;
    Span cur;
    while (!ea.done() || !eb.done()) {
        bool take_a;
        if (ea.done()) take_a = false;
        else if (eb.done()) take_a = true;
        else if (!coincident(ea.t(), eb.t())) take_a = ea.t() < eb.t();
        else if (ea.exit() != eb.exit()) take_a = !ea.exit();  // entries first
        else take_a = true;
        double t;
        Boundary bd;
        if (take_a) {
            t = ea.t();
            bd = ea.b();
            in_a = !ea.exit();
            ea.next();
        } else {
            t = eb.t();
            bd = eb.b();
            if (hide_b) bd.leaf = nullptr;
            in_b = !eb.exit();
            eb.next();
        }
        const bool r = intersect ? (in_a && in_b) : (in_a || in_b);
        if (r == in_r) continue;
        in_r = r;
        if (r) {
            if (!out.empty() && coincident(out.back().t1, t)) {
                cur = out.back();  // a gap of rounding size: the surfaces touch, fuse the spans
                out.truncate(out.size() - 1);
            } else {
                cur.t0 = t;
                cur.b0 = bd;
            }
        } else if (!coincident(cur.t0, t)) {
            cur.t1 = t;
            cur.b1 = bd;
            out.push_back(cur);
        }
    }
}

// One span per operand, the overwhelmingly common case: the sweep's four ends in closed
// form. Every decision below is the one the sweep loop makes at that step (the same
// coincident() and < tests in the same order), so the result is identical bit for bit.
// a_first(x, x_exit, y, y_exit): whether the loop processes end x of `a` before end y of `b`.
inline bool a_first(double x, bool x_exit, double y, bool y_exit) {
    if (!coincident(x, y)) return x < y;
    if (x_exit != y_exit) return !x_exit;  // entries first
    return true;
}

inline void push_span(SpanList& out, double t0, const Boundary& b0, double t1, const Boundary& b1) {
    if (!coincident(t0, t1)) out.push_back(Span{t0, t1, b0, b1});
}

void sweep11(const Span& a, const Span& b, bool intersect, bool hide_b, SpanList& out) {
    out.clear();
    Boundary B0 = b.b0, B1 = b.b1;
    if (hide_b) B0.leaf = B1.leaf = nullptr;
    const bool a_enters_first = a_first(a.t0, false, b.t0, false);
    if (intersect) {
        // the result starts at the second entry, if that comes before the first exit, and
        // ends at the first exit
        if (a_enters_first) {
            if (a_first(a.t1, true, b.t0, false)) return;
            if (a_first(a.t1, true, b.t1, true)) push_span(out, b.t0, B0, a.t1, a.b1);
            else push_span(out, b.t0, B0, b.t1, B1);
        } else {
            if (!a_first(a.t0, false, b.t1, true)) return;
            if (a_first(a.t1, true, b.t1, true)) push_span(out, a.t0, a.b0, a.t1, a.b1);
            else push_span(out, a.t0, a.b0, b.t1, B1);
        }
        return;
    }
    // union: two spans if the first exit comes before the second entry (they are then not
    // coincident, so no fusing), else one span to the last exit
    if (a_enters_first) {
        if (a_first(a.t1, true, b.t0, false)) {
            push_span(out, a.t0, a.b0, a.t1, a.b1);
            push_span(out, b.t0, B0, b.t1, B1);
        } else if (a_first(a.t1, true, b.t1, true)) {
            push_span(out, a.t0, a.b0, b.t1, B1);
        } else {
            push_span(out, a.t0, a.b0, a.t1, a.b1);
        }
    } else {
        if (!a_first(a.t0, false, b.t1, true)) {
            push_span(out, b.t0, B0, b.t1, B1);
            push_span(out, a.t0, a.b0, a.t1, a.b1);
        } else if (a_first(a.t1, true, b.t1, true)) {
            push_span(out, b.t0, B0, b.t1, B1);
        } else {
            push_span(out, b.t0, B0, a.t1, a.b1);
        }
    }
}

// a - b for one span each, as the sweep of a against complement(b) = [-inf, b.t0] and
// [b.t1, +inf] (b.t0 > -inf and b.t1 < +inf; the other cases leave at most one gap).
void difference11(const Span& a, const Span& b, SpanList& out) {
    out.clear();
    const Boundary C0 = flipped(b.b0), C1 = flipped(b.b1);  // the gaps' inner ends
    // Both inside, current span from (s, S), heads a.t1 and the first gap's exit b.t0.
    auto inside_first_gap = [&](double s, const Boundary& S) {
        if (a_first(a.t1, true, b.t0, true)) {
            push_span(out, s, S, a.t1, a.b1);
            return;
        }
        push_span(out, s, S, b.t0, C0);
        if (a_first(a.t1, true, b.t1, false)) return;
        double c0 = b.t1;
        Boundary cb = C1;
        if (!out.empty() && coincident(out.back().t1, b.t1)) {  // a gap of rounding size
            c0 = out.back().t0;
            cb = out.back().b0;
            out.clear();
        }
        if (a_first(a.t1, true, kInf, true)) push_span(out, c0, cb, a.t1, a.b1);
        else push_span(out, c0, cb, kInf, Boundary{});
    };
    if (a_first(a.t0, false, -kInf, false)) {
        // a starts at -inf: the gap's entry at -inf then starts the result, with no surface
        inside_first_gap(-kInf, Boundary{});
        return;
    }
    if (a_first(a.t0, false, b.t0, true)) {
        inside_first_gap(a.t0, a.b0);
        return;
    }
    if (a_first(a.t0, false, b.t1, false)) {
        // a enters inside b: the result starts where it leaves b
        if (a_first(a.t1, true, b.t1, false)) return;
        if (a_first(a.t1, true, kInf, true)) push_span(out, b.t1, C1, a.t1, a.b1);
        else push_span(out, b.t1, C1, kInf, Boundary{});
        return;
    }
    // a enters after b: in the second gap
    if (!a_first(a.t0, false, kInf, true)) return;
    if (a_first(a.t1, true, kInf, true)) push_span(out, a.t0, a.b0, a.t1, a.b1);
    else push_span(out, a.t0, a.b0, kInf, Boundary{});
}

// a := a op b (spans only); one span each is written straight back into a.
void sweep_into(SpanList& a, const SpanList& b, bool intersect, bool hide_b) {
    if (a.size() == 1 && b.size() == 1) {
        const Span x = a[0], y = b[0];  // copies: a is overwritten
        sweep11(x, y, intersect, hide_b, a);
        return;
    }
    SpanList out;
    sweep(SpanEnds(a), SpanEnds(b), intersect, hide_b, out);
    a = std::move(out);
}

// Where t lies relative to a span list: 2 strictly inside a span (farther than the
// coincidence tolerance from its ends), 1 on an end (within the tolerance), 0 outside.
int locate(const SpanList& s, double t) {
    for (const Span& sp : s) {
        if (coincident(t, sp.t0) || coincident(t, sp.t1)) return 1;
        if (t < sp.t0) return 0;
        if (t < sp.t1) return 2;
    }
    return 0;
}

void keep_sheets(SheetList& out, const SheetList& from, const SpanList& other, bool inside) {
    for (const Sheet& s : from) {
        const bool keep = s.inner ? locate(other, s.t) == (inside ? 2 : 0) : in_spans(other, s.t) == inside;
        if (keep) out.push_back(s);
    }
}

// The ends of `from` strictly inside `other` (with lo <= t <= hi), as inner crossings, in order.
void inner_ends(SheetList& out, const SpanList& from, const SpanList& other, double lo, double hi) {
    if (from.empty() || other.empty()) return;
    // Cheap common case: the operands do not overlap along the line at all.
    if (from[from.size() - 1].t1 <= other[0].t0 || from[0].t0 >= other[other.size() - 1].t1) return;
    for (const Span& sp : from) {
        if (sp.b0.leaf && sp.t0 >= lo && sp.t0 <= hi && locate(other, sp.t0) == 2)
            out.push_back(Sheet{sp.t0, sp.b0, true});
        if (sp.b1.leaf && sp.t1 >= lo && sp.t1 <= hi && locate(other, sp.t1) == 2)
            out.push_back(Sheet{sp.t1, sp.b1, true});
    }
}

void merge_sorted(SheetList& a, const SheetList& b) {
    if (b.empty()) return;
    SheetList out;
    std::size_t i = 0, j = 0;
    while (i < a.size() || j < b.size()) {
        if (j >= b.size() || (i < a.size() && a[i].t <= b[j].t)) out.push_back(a[i++]);
        else out.push_back(b[j++]);
    }
    a = std::move(out);
}

void combine(Hits& a, const Hits& b, bool intersect, int sheet_rule) {
    // sheet_rule: 0 keep all, 1 keep outside the other volume, 2 keep inside it
    if (sheet_rule != 0 && (!a.sheets.empty() || !b.sheets.empty())) {
        SheetList sa, sb;
        keep_sheets(sa, a.sheets, b.spans, sheet_rule == 2);
        keep_sheets(sb, b.sheets, a.spans, sheet_rule == 2);
        merge_sorted(sa, sb);
        a.sheets = std::move(sa);
    } else {
        merge_sorted(a.sheets, b.sheets);
    }
    sweep_into(a.spans, b.spans, intersect, false);
}

}  // namespace

void combine_union(Hits& a, const Hits& b, double lo, double hi) {
    SheetList ia, ib;
    inner_ends(ia, a.spans, b.spans, lo, hi);
    inner_ends(ib, b.spans, a.spans, lo, hi);
    combine(a, b, false, 0);
    if (ia.empty() && ib.empty()) return;
    merge_sorted(ia, ib);
    merge_sorted(a.sheets, ia);
    // Two inner crossings at one surface position (coincident child faces, both inside a
    // third child) are one surface: the first in order is kept.
    SheetList out;
    for (const Sheet& sh : a.sheets) {
        if (sh.inner && !out.empty() && out.back().inner && coincident(out.back().t, sh.t)) continue;
        out.push_back(sh);
    }
    a.sheets = std::move(out);
}
void combine_merge(Hits& a, const Hits& b) { combine(a, b, false, 1); }

void combine_difference(Hits& a, const Hits& b) {
    if (!a.sheets.empty()) {
        // a's sheets are kept inside the complement's closed spans: build it
        Hits c = b;
        complement(c);
        combine(a, c, true, 2);
        return;
    }
    // As combine(a, complement(b), true, 2) with no sheets in a: b's plain sheets (the
    // complement drops the inner ones) are kept inside a's volume.
    if (!b.sheets.empty()) {
        SheetList kept;
        for (const Sheet& sh : b.sheets)
            if (!sh.inner && in_spans(a.spans, sh.t)) kept.push_back(sh);
        a.sheets = std::move(kept);
    }
    if (a.spans.size() == 1 && b.spans.size() == 1) {
        const Span x = a.spans[0], y = b.spans[0];  // copies: a.spans is overwritten
        // complement(b) has a gap below y if y.t0 > -inf and one above it if y.t1 < inf
        const bool below = y.t0 > -kInf, above = y.t1 < kInf;
        if (below && above) difference11(x, y, a.spans);
        else if (below) sweep11(x, Span{-kInf, y.t0, Boundary{}, flipped(y.b0)}, true, false, a.spans);
        else if (above) sweep11(x, Span{y.t1, kInf, flipped(y.b1), Boundary{}}, true, false, a.spans);
        else a.spans.clear();
        return;
    }
    SpanList out;
    sweep(SpanEnds(a.spans), ComplementEnds(b.spans), true, false, out);
    a.spans = std::move(out);
}

namespace detail {
void sweep_general(const SpanList& a, const SpanList& b, bool intersect, bool hide_b, SpanList& out) {
    sweep(SpanEnds(a), SpanEnds(b), intersect, hide_b, out);
}
}  // namespace detail
void combine_intersection(Hits& a, const Hits& b) { combine(a, b, true, 2); }

void apply_clip(Hits& a, const Hits& clip) {
    if (!a.sheets.empty()) {
        SheetList kept;
        keep_sheets(kept, a.sheets, clip.spans, true);
        a.sheets = std::move(kept);
    }
    sweep_into(a.spans, clip.spans, true, true);
}

}  // namespace pov::trace
