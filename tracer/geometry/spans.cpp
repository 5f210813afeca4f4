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

// Walks the ends of a span list in order: even index = entry, odd = exit.
struct EndStream {
    const SpanList& s;
    std::size_t k = 0;
    bool done() const { return k >= 2 * s.size(); }
    double t() const { return (k & 1) ? s[k >> 1].t1 : s[k >> 1].t0; }
    bool exit() const { return (k & 1) != 0; }
    const Boundary& b() const { return (k & 1) ? s[k >> 1].b1 : s[k >> 1].b0; }
};

// Span ends closer than this (relative to |t|, at least 1) are one surface position: faces
// that coincide in the scene but went through different transforms differ by a few ulps.
constexpr double kCoincide = 1e-9;

bool coincident(double a, double b) {
    if (std::isinf(a) || std::isinf(b)) return a == b;
    return std::abs(b - a) <= kCoincide * std::max({1.0, std::abs(a), std::abs(b)});
}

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
void sweep(const SpanList& a, const SpanList& b, bool intersect, bool hide_b, SpanList& out) {
    out.clear();
    EndStream ea{a}, eb{b};
    bool in_a = false, in_b = false, in_r = false;
    Span cur;
    while (!ea.done() || !eb.done()) {
        bool take_a;
        if (ea.done()) take_a = false;
        else if (eb.done()) take_a = true;
        else if (!coincident(ea.t(), eb.t())) take_a = ea.t() < eb.t();
        else if (ea.exit() != eb.exit()) take_a = !ea.exit();  // entries first
        else take_a = true;
        EndStream& e = take_a ? ea : eb;
        const double t = e.t();
        Boundary bd = e.b();
        if (!take_a && hide_b) bd.leaf = nullptr;
        (take_a ? in_a : in_b) = !e.exit();
        ++e.k;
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
    SpanList out;
    sweep(a.spans, b.spans, intersect, false, out);
    a.spans = std::move(out);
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
void combine_intersection(Hits& a, const Hits& b) { combine(a, b, true, 2); }

void apply_clip(Hits& a, const Hits& clip) {
    if (!a.sheets.empty()) {
        SheetList kept;
        keep_sheets(kept, a.sheets, clip.spans, true);
        a.sheets = std::move(kept);
    }
    SpanList out;
    sweep(a.spans, clip.spans, true, true, out);
    a.spans = std::move(out);
}

}  // namespace pov::trace
