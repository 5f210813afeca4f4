// parametric: POV-Ray 3.7's search (shape/fpmetric.cpp) of the uv rectangle. A stack of uv
// rectangles, each bounded per coordinate from its four corners widened by max_gradient; a
// rectangle whose coordinate bounds, turned into ray intervals, miss the ray's stretch in the
// container (or one another) is dropped; else its longer side is halved, lower half first, until
// it is smaller than the accuracy in uv or along the ray; the nearest such place is the hit.
// See docs/functions.md ("Parametric").
#include "tracer/geometry/parametric.hpp"

#include <algorithm>
#include <cmath>

#include "tracer/function/program.hpp"

namespace pov::trace {

namespace {
constexpr double kParallel = 1e-10;   // a direction component this small counts as 0
constexpr long kMaxSector = 10000000;  // POV-Ray's cap on sector numbers
constexpr int kStack = 64;
constexpr int kUvBits = 15;            // per coordinate in the part number

// POV-Ray's bound of a function over a segment of length dx with end values a and b, if its
// slope is at most g there.
void interval(double dx, double a, double b, double g, double& lo, double& hi) {
    double ofs = g * (dx - std::abs(a - b) / g) / 2.0;
    if (ofs < 0.0) ofs = 0.0;
    hi = std::max(a, b) + ofs;
    lo = std::min(a, b) - ofs;
}
}  // namespace

double ParametricData::eval(int k, double u, double v) const {
    const fn::Program& p = *f[k];
    double args[8] = {u, v, 0, 0, 0, 0, 0, 0};
    if (p.arity() <= 8) return p.eval(args);
    std::vector<double> many(std::size_t(p.arity()), 0.0);
    many[0] = u;
    many[1] = v;
    return p.eval(many.data());
}

void ParametricData::bounds(int k, const Vec2& a, const Vec2& b, double& low, double& high) const {
    const double f00 = eval(k, a.x, a.y) - accuracy, f01 = eval(k, a.x, b.y) - accuracy;
    const double f10 = eval(k, b.x, a.y) - accuracy, f11 = eval(k, b.x, b.y) - accuracy;
    double l0, h0, l1, h1, junk;
    interval(b.y - a.y, f00, f01, max_gradient, l0, h0);
    interval(b.y - a.y, f10, f11, max_gradient, l1, h1);
    interval(b.x - a.x, h0, h1, max_gradient, junk, high);
    interval(b.x - a.x, l0, l1, max_gradient, low, junk);
}

void ParametricData::build_precompute() {
    if (precompute_depth <= 0) return;
    const std::size_t n = std::size_t(1) << precompute_depth;
    const std::size_t leaves = n / 2;  // sectors n/2 .. n-1 are evaluated, the rest combined
    for (int k = 0; k < 3; ++k) {
        if (!precompute[k]) continue;
        pre_lo[std::size_t(k)].assign(n, 0.0);
        pre_hi[std::size_t(k)].assign(n, 0.0);
    }
    precompute_sector(1, leaves, uv_lo, uv_hi);
}

void ParametricData::precompute_sector(std::size_t sector, std::size_t leaves, Vec2 a, Vec2 b) {
    if (sector >= leaves) {
        for (int k = 0; k < 3; ++k)
            if (precompute[k]) bounds(k, a, b, pre_lo[std::size_t(k)][sector], pre_hi[std::size_t(k)][sector]);
        return;
    }
    // the longer side is halved (v when strictly longer), as the search does
    if (b.x - a.x < b.y - a.y) {
        const double m = 0.5 * (a.y + b.y);
        precompute_sector(2 * sector, leaves, a, Vec2(b.x, m));
        precompute_sector(2 * sector + 1, leaves, Vec2(a.x, m), b);
    } else {
        const double m = 0.5 * (a.x + b.x);
        precompute_sector(2 * sector, leaves, a, Vec2(m, b.y));
        precompute_sector(2 * sector + 1, leaves, Vec2(m, a.y), b);
    }
    for (int k = 0; k < 3; ++k) {
        if (!precompute[k]) continue;
        auto& lo = pre_lo[std::size_t(k)];
        auto& hi = pre_hi[std::size_t(k)];
        hi[sector] = std::max(hi[2 * sector], hi[2 * sector + 1]);
        lo[sector] = std::min(lo[2 * sector], lo[2 * sector + 1]);
    }
}

void ParametricShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    const ParametricData& D = *data;
    double t1, t2;
    if (D.sphere) {
        if (!sphere_roots(SphereShape{D.c, D.r}, o, d, t1, t2)) return;
    } else {
        int f1, f2;
        if (!box_roots(BoxShape{D.lo, D.hi}, o, d, t1, t2, f1, f2)) return;
    }
    // POV-Ray starts 4 accuracies past the container's entry (or the ray's start)
    if (t1 == t2) t1 = 0.0;
    t1 = std::max(t1, wlo) + 4.0 * D.accuracy;
    t2 = std::min(t2, whi);
    if (t1 > t2) return;
    const double acc = D.accuracy;
    const long max_pre[3] = {D.precompute[0] ? (1L << D.precompute_depth) : 0,
                             D.precompute[1] ? (1L << D.precompute_depth) : 0,
                             D.precompute[2] ? (1L << D.precompute_depth) : 0};
    Vec2 lo_s[kStack], hi_s[kStack];
    long sector[kStack];
    int i = 0;
    lo_s[0] = D.uv_lo;
    hi_s[0] = D.uv_hi;
    sector[0] = 1;
    double best = kInf;
    Vec2 best_uv(0.0);
    while (i >= 0) {
        const Vec2 a = lo_s[i], b = hi_s[i];
        double len = b.x - a.x;
        int split = 0;
        if (b.y - a.y > len) {
            len = b.y - a.y;
            split = 1;
        }
        double tlen = 0.0, tpot = 0.0;
        double rmin[3] = {0, 0, 0}, rmax[3] = {0, 0, 0};
        bool parallel[3] = {false, false, false};
        bool culled = false;
        for (int k = 0; k < 3 && !culled; ++k) {
            double low, high;
            if (sector[i] < max_pre[k]) {
                low = D.pre_lo[std::size_t(k)][std::size_t(sector[i])];
                high = D.pre_hi[std::size_t(k)][std::size_t(sector[i])];
            } else {
                D.bounds(k, a, b, low, high);
            }
            if (std::abs(d[k]) < kParallel) {
                parallel[k] = true;
                if (high < o[k] || low > o[k]) culled = true;
                continue;
            }
            double ta = (high - o[k]) / d[k], tb = (low - o[k]) / d[k];
            if (ta > tb) std::swap(ta, tb);
            if (ta > t2 || tb < t1 || ta > best) {
                culled = true;
                continue;
            }
            tpot = ta;
            for (int j = 0; j < k; ++j)
                if (!parallel[j] && (ta > rmax[j] || tb < rmin[j])) culled = true;
            rmin[k] = ta;
            rmax[k] = tb;
            tlen = std::max(tlen, tb - ta);
        }
        if (culled) {
            --i;
            continue;
        }
        len = std::min(len, tlen);
        if (len < acc || i + 1 >= kStack) {
            if (best > tpot && tpot > t1) {
                best = tpot;
                best_uv = a;
            }
            --i;
            continue;
        }
        // halve the longer side: the lower half goes on top of the stack
        sector[i] = std::min(sector[i] * 2, kMaxSector);
        sector[i + 1] = sector[i];
        sector[i] += 1;
        lo_s[i + 1] = a;
        hi_s[i + 1] = b;
        const double mid = 0.5 * (a[split] + b[split]);
        hi_s[i + 1][split] = mid;
        lo_s[i][split] = mid;
        ++i;
    }
    if (!(best < t2)) return;
    // the hit's uv, quantised into the part number (normal() refines it from the point)
    const Vec2 span = D.uv_hi - D.uv_lo;
    const double scale = double((1 << kUvBits) - 1);
    auto q = [&](double v, double lo, double w) {
        const double s = w > 0.0 ? (v - lo) / w : 0.0;
        return int(std::lround(std::clamp(s, 0.0, 1.0) * scale));
    };
    const int part = (q(best_uv.x, D.uv_lo.x, span.x) << kUvBits) | q(best_uv.y, D.uv_lo.y, span.y);
    out.sheets.push_back(Sheet{best, Boundary{leaf, part, false}});
}

bool ParametricShape::inside(const Vec3&) const { return false; }

Vec3 ParametricShape::normal(const Vec3& p, int part, Vec2& uv_out) const {
    const ParametricData& D = *data;
    const Vec2 span = D.uv_hi - D.uv_lo;
    const double scale = double((1 << kUvBits) - 1);
    const int mask = (1 << kUvBits) - 1;
    Vec2 uv(D.uv_lo.x + span.x * double((part >> kUvBits) & mask) / scale,
            D.uv_lo.y + span.y * double(part & mask) / scale);
    // a few Gauss-Newton steps to the uv whose point is the hit (the part holds it to 1/32767
    // of the rectangle); kept only while it brings the point closer
    const double h = D.accuracy;
    Vec3 s = D.point(uv.x, uv.y);
    for (int it = 0; it < 3; ++it) {
        const Vec3 su = (D.point(uv.x + h, uv.y) - s) / h, sv = (D.point(uv.x, uv.y + h) - s) / h;
        const Vec3 r = p - s;
        const double a = glm::dot(su, su), b = glm::dot(su, sv), c = glm::dot(sv, sv);
        const double det = a * c - b * b;
        if (!(std::abs(det) > 1e-300)) break;
        const double ru = glm::dot(su, r), rv = glm::dot(sv, r);
        const Vec2 next(uv.x + (c * ru - b * rv) / det, uv.y + (a * rv - b * ru) / det);
        const Vec3 sn = D.point(next.x, next.y);
        if (!(glm::dot(p - sn, p - sn) < glm::dot(r, r))) break;
        uv = next;
        s = sn;
    }
    uv_out = uv;
    // POV-Ray's normal: forward differences with the accuracy as step, du x dv
    const Vec3 ru = D.point(uv.x + h, uv.y) - s, rv = D.point(uv.x, uv.y + h) - s;
    const Vec3 n = glm::cross(ru, rv);
    return glm::dot(n, n) > 0.0 ? n : Vec3(1.0, 0.0, 0.0);
}

AABB ParametricShape::bounds() const {
    const ParametricData& D = *data;
    if (D.sphere) return AABB{D.c - Vec3(D.r), D.c + Vec3(D.r)};
    return AABB{D.lo, D.hi};
}

bool ParametricShape::solid() const { return false; }

}  // namespace pov::trace
