// blob: the field of every component is s (1 - q / r^2)^2 where q < r^2 (q: the squared
// distance in the component's frame, to the centre or to the cylinder's axis), zero beyond;
// the surface is where the sum reaches the threshold (POV-Ray 3.7's field, docs/shapes.md).
// Along a line q is quadratic in t, so between two consecutive ends of the components'
// intervals of influence the field minus the threshold is one quartic: solved exactly there
// (polynomial.hpp), on a line re-centred in the blob's bounding box.
#include <algorithm>
#include <cmath>
#include <vector>

#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

namespace {

struct Active {
    double a, b;     // the interval of influence (re-centred parameter)
    double q[3];     // q(s) = q[0] + q[1] s + q[2] s^2
    const BlobElement* e;
};

struct Event {
    double s;
};

thread_local std::vector<Active> tl_active;
thread_local std::vector<double> tl_cuts;
thread_local std::vector<Crossing> tl_blob_crossings;

// The s range where the quadratic q(s) < r2: false if empty.
bool below(const double* q, double r2, double& a, double& b) {
    const double A = q[2], B = q[1], C = q[0] - r2;
    if (A == 0.0) {
        if (B == 0.0) {
            if (C < 0.0) {
                a = -kInf;
                b = kInf;
                return true;
            }
            return false;
        }
        const double r = -C / B;
        if (B > 0.0) {
            a = -kInf;
            b = r;
        } else {
            a = r;
            b = kInf;
        }
        return true;
    }
    const double disc = B * B - 4.0 * A * C;
    if (!(disc > 0.0)) return false;
    const double h = -0.5 * (B + std::copysign(std::sqrt(disc), B));
    double r0 = h / A, r1 = C / h;
    if (r0 > r1) std::swap(r0, r1);
    a = r0;
    b = r1;
    return true;
}

// The s range where z0 + s dz lies in [lo, hi] (either may be infinite).
bool slab(double z0, double dz, double lo, double hi, double& a, double& b) {
    if (dz == 0.0) {
        if (z0 < lo || z0 > hi) return false;
        a = -kInf;
        b = kInf;
        return true;
    }
    double s0 = (lo - z0) / dz, s1 = (hi - z0) / dz;
    if (s0 > s1) std::swap(s0, s1);
    a = s0;
    b = s1;
    return true;
}

}  // namespace

double BlobElement::field(const Vec3& p) const {
    const Vec3 l = m * p + m_t;
    double q;
    switch (kind) {
    case Sphere: q = glm::dot(l, l); break;
    case Cylinder:
        if (l.z < 0.0 || l.z > len) return 0.0;
        q = l.x * l.x + l.y * l.y;
        break;
    case BaseCap:
        if (l.z > 0.0) return 0.0;
        q = glm::dot(l, l);
        break;
    case ApexCap:
    default:
        if (l.z < 0.0) return 0.0;
        q = glm::dot(l, l);
        break;
    }
    if (!(q < r2)) return 0.0;
    return (c0 * q + c1) * q + c2;
}

double BlobShape::field(const Vec3& p) const {
    double f = 0.0;
    for (const BlobElement& e : *elements) f += e.field(p);
    return f;
}

bool BlobShape::inside(const Vec3& p) const { return field(p) > threshold; }

void BlobShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    const bool unbounded = !(threshold > 0.0);
    // re-centre in the bounding box (a miss leaves nothing when the outside is outside)
    double lo = -kInf, hi = kInf;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0.0) {
            if (o[i] < box.lo[i] || o[i] > box.hi[i]) {
                lo = kInf;
                break;
            }
            continue;
        }
        double s0 = (box.lo[i] - o[i]) / d[i], s1 = (box.hi[i] - o[i]) / d[i];
        if (s0 > s1) std::swap(s0, s1);
        lo = std::max(lo, s0);
        hi = std::min(hi, s1);
    }
    std::vector<Crossing>& xs = tl_blob_crossings;
    xs.clear();
    if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) {
        if (unbounded) spans_from_crossings(xs.data(), 0, leaf, o, d, 0.0, wlo, whi, true, true,
                                            [&](const Vec3& p) { return inside(p); },
                                            [](const Crossing& c, bool) { return c.part; }, out);
        return;
    }
    const double tc = 0.5 * (lo + hi);
    const Vec3 p = o + tc * d;
    std::vector<Active>& act = tl_active;
    act.clear();
    std::vector<double>& cuts = tl_cuts;
    cuts.clear();
    for (const BlobElement& e : *elements) {
        const Vec3 lp = e.m * p + e.m_t, ld = e.m * d;
        Active a;
        a.e = &e;
        double s0, s1;
        if (e.kind == BlobElement::Cylinder) {
            a.q[0] = lp.x * lp.x + lp.y * lp.y;
            a.q[1] = 2.0 * (lp.x * ld.x + lp.y * ld.y);
            a.q[2] = ld.x * ld.x + ld.y * ld.y;
        } else {
            a.q[0] = glm::dot(lp, lp);
            a.q[1] = 2.0 * glm::dot(lp, ld);
            a.q[2] = glm::dot(ld, ld);
        }
        if (!below(a.q, e.r2, s0, s1)) continue;
        double z0 = -kInf, z1 = kInf;
        bool ok = true;
        if (e.kind == BlobElement::Cylinder) ok = slab(lp.z, ld.z, 0.0, e.len, z0, z1);
        else if (e.kind == BlobElement::BaseCap) ok = slab(lp.z, ld.z, -kInf, 0.0, z0, z1);
        else if (e.kind == BlobElement::ApexCap) ok = slab(lp.z, ld.z, 0.0, kInf, z0, z1);
        if (!ok) continue;
        a.a = std::max(s0, z0);
        a.b = std::min(s1, z1);
        if (!(a.a < a.b) || !std::isfinite(a.a) || !std::isfinite(a.b)) continue;
        act.push_back(a);
        cuts.push_back(a.a);
        cuts.push_back(a.b);
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const double u = cuts[k], v = cuts[k + 1];
        const double mid = 0.5 * (u + v);
        double c[5] = {-threshold, 0.0, 0.0, 0.0, 0.0};
        bool any = false;
        for (const Active& a : act) {
            if (!(a.a <= mid && mid <= a.b)) continue;
            any = true;
            const BlobElement& e = *a.e;
            const double A = a.q[2], B = a.q[1], C = a.q[0];
            // c0 q^2 + c1 q + c2
            c[4] += e.c0 * A * A;
            c[3] += e.c0 * 2.0 * A * B;
            c[2] += e.c0 * (B * B + 2.0 * A * C) + e.c1 * A;
            c[1] += e.c0 * 2.0 * B * C + e.c1 * B;
            c[0] += e.c0 * C * C + e.c1 * C + e.c2;
        }
        if (!any) continue;
        int deg = 4;
        while (deg > 0 && c[deg] == 0.0) --deg;
        if (deg == 0) continue;
        double r[4];
        const int n = polynomial_roots(c, deg, u, v, r);
        for (int i = 0; i < n; ++i) xs.push_back({r[i], 0});
    }
    spans_from_crossings(xs.data(), int(xs.size()), leaf, p, d, tc, wlo, whi, true, unbounded,
                         [&](const Vec3& q) { return inside(q); }, [](const Crossing& c, bool) { return c.part; }, out);
}

Vec3 BlobShape::normal(const Vec3& p, int, Vec2&) const {
    Vec3 g(0.0);
    for (const BlobElement& e : *elements) {
        const Vec3 l = e.m * p + e.m_t;
        Vec3 dq;
        double q;
        switch (e.kind) {
        case BlobElement::Cylinder:
            if (l.z < 0.0 || l.z > e.len) continue;
            q = l.x * l.x + l.y * l.y;
            dq = Vec3(2.0 * l.x, 2.0 * l.y, 0.0);
            break;
        case BlobElement::BaseCap:
            if (l.z > 0.0) continue;
            q = glm::dot(l, l);
            dq = 2.0 * l;
            break;
        case BlobElement::ApexCap:
            if (l.z < 0.0) continue;
            q = glm::dot(l, l);
            dq = 2.0 * l;
            break;
        default:
            q = glm::dot(l, l);
            dq = 2.0 * l;
            break;
        }
        if (!(q < e.r2)) continue;
        g += glm::transpose(e.m) * ((2.0 * e.c0 * q + e.c1) * dq);
    }
    return -g;
}

AABB BlobShape::bounds() const { return threshold > 0.0 ? box : AABB::everything(); }
bool BlobShape::solid() const { return true; }

}  // namespace pov::trace
