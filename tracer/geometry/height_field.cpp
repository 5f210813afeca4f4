// height_field: a grid of heights, each cell two triangles, (x,z),(x+1,z),(x,z+1) and
// (x+1,z+1),(x,z+1),(x+1,z), as POV-Ray 3.7 splits it (docs/shapes.md). The ray is walked
// through a grid of 8x8-cell blocks (blocks its height range cannot meet are skipped), then
// through the cells; in each cell the ray's height above the surface is linear on each of the
// two triangles, and the values at the cell and diagonal boundaries are shared between the
// pieces, so a crossing is never lost or doubled on an edge. Visible crossings are those at or
// above the box floor (max(min height, water_level) - 0.001, POV-Ray's); the footprint walls
// and the floor are invisible span ends, and the gaps are classified by the inside test.
#include <algorithm>
#include <cmath>
#include <vector>

#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

namespace {

// The cells of a uniform grid (cells `cell` wide, nx by nz of them) that o + t d passes over
// for t in [ta, tb], in order: f(ix, iz, t0, t1) with consecutive ranges sharing their ends.
template <class F>
void grid_walk(double ox, double oz, double dx, double dz, double ta, double tb, double cell, int nx, int nz, F&& f) {
    const double x = ox + ta * dx, z = oz + ta * dz;
    int ix = std::clamp(int(std::floor(x / cell)), 0, nx - 1);
    int iz = std::clamp(int(std::floor(z / cell)), 0, nz - 1);
    const int sx = dx > 0.0 ? 1 : -1, sz = dz > 0.0 ? 1 : -1;
    auto next_x = [&] { return dx == 0.0 ? kInf : ((ix + (dx > 0.0 ? 1 : 0)) * cell - ox) / dx; };
    auto next_z = [&] { return dz == 0.0 ? kInf : ((iz + (dz > 0.0 ? 1 : 0)) * cell - oz) / dz; };
    double tx = next_x(), tz = next_z();
    double t0 = ta;
    for (int guard = 0; guard < 4 * (nx + nz) + 8; ++guard) {
        const double t1 = std::min({tx, tz, tb});
        if (t1 > t0 || t1 >= tb) {
            if (!f(ix, iz, t0, std::max(t0, t1))) return;
        }
        if (t1 >= tb) return;
        if (tx <= tz) {
            ix += sx;
            if (ix < 0 || ix >= nx) return;
            tx = next_x();
        } else {
            iz += sz;
            if (iz < 0 || iz >= nz) return;
            tz = next_z();
        }
        t0 = std::max(t0, t1);
    }
}

thread_local std::vector<Crossing> tl_crossings;

}  // namespace

std::shared_ptr<const HeightFieldData> make_height_field(int w, int h, const std::vector<double>& rows,
                                                         double water_level, bool smooth) {
    auto d = std::make_shared<HeightFieldData>();
    d->w = w;
    d->h = h;
    d->height.resize(std::size_t(w) * std::size_t(h));
    double lo = kInf, hi = -kInf;
    for (int z = 0; z < h; ++z)
        for (int x = 0; x < w; ++x) {
            // grid row z is image row h - 1 - z (the image's top row is at z = h - 1)
            const double v = rows[std::size_t(h - 1 - z) * std::size_t(w) + std::size_t(x)];
            d->height[std::size_t(z) * std::size_t(w) + std::size_t(x)] = v;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    d->water = std::max(lo, 65536.0 * water_level) - 0.001;
    d->top = hi + 0.001;
    d->smooth = smooth;
    const int cw = w - 1, ch = h - 1;  // cells
    const int B = HeightFieldData::kBlock;
    d->bw = (cw + B - 1) / B;
    d->bh = (ch + B - 1) / B;
    d->bmin.assign(std::size_t(d->bw) * std::size_t(d->bh), kInf);
    d->bmax.assign(std::size_t(d->bw) * std::size_t(d->bh), -kInf);
    for (int bz = 0; bz < d->bh; ++bz)
        for (int bx = 0; bx < d->bw; ++bx) {
            double mn = kInf, mx = -kInf;
            for (int z = bz * B; z <= std::min(ch, (bz + 1) * B); ++z)
                for (int x = bx * B; x <= std::min(cw, (bx + 1) * B); ++x) {
                    mn = std::min(mn, d->at(x, z));
                    mx = std::max(mx, d->at(x, z));
                }
            d->bmin[std::size_t(bz) * std::size_t(d->bw) + std::size_t(bx)] = mn;
            d->bmax[std::size_t(bz) * std::size_t(d->bw) + std::size_t(bx)] = mx;
        }
    if (smooth) {
        // POV-Ray's vertex normals: the sum of the unit normals of the (up to four) triangles
        // around the vertex in grid units, normalised and stored as 16-bit integers.
        d->vertex_normals.resize(d->height.size());
        auto tri = [&](int x0, int z0, int x1, int z1, int x2, int z2, Vec3& n) {
            if (x0 < 0 || z0 < 0 || x1 < 0 || z1 < 0 || x2 < 0 || z2 < 0 || x0 > cw || x1 > cw || x2 > cw || z0 > ch ||
                z1 > ch || z2 > ch)
                return;
            const Vec3 v0(x0, d->at(x0, z0), z0), v1(x1, d->at(x1, z1), z1), v2(x2, d->at(x2, z2), z2);
            Vec3 nt = glm::cross(v2 - v0, v1 - v0);
            const double l = glm::length(nt);
            if (!(l > 0.0)) return;
            nt /= l;
            if (nt.y < 0.0) nt = -nt;
            n += nt;
        };
        for (int z = 0; z <= ch; ++z)
            for (int x = 0; x <= cw; ++x) {
                Vec3 n(0.0);
                tri(x, z, x + 1, z, x, z + 1, n);
                tri(x, z, x, z + 1, x - 1, z, n);
                tri(x, z, x - 1, z, x, z - 1, n);
                tri(x, z, x, z - 1, x + 1, z, n);
                const double l = glm::length(n);
                n = l > 0.0 ? n / l : Vec3(0.0, 1.0, 0.0);
                d->vertex_normals[std::size_t(z) * std::size_t(w) + std::size_t(x)] =
                    Vec3(std::trunc(32767.0 * n.x), std::trunc(32767.0 * n.y), std::trunc(32767.0 * n.z));
            }
    }
    return d;
}

bool HeightFieldShape::inside(const Vec3& p) const {
    const HeightFieldData& g = *data;
    const double W = g.w - 1, H = g.h - 1;
    if (p.x < 0.0 || p.x >= W || p.z < 0.0 || p.z >= H) return false;
    if (p.y >= g.top) return false;
    if (p.y < g.water) return true;
    // below the triangle through the raw heights (the visible surface): POV-Ray's test lifts
    // the corners under water first, which differs from its visible surface in the cells the
    // water line crosses (docs/shapes.md)
    const int px = std::min(int(p.x), g.w - 2), pz = std::min(int(p.z), g.h - 2);
    const double x = p.x - px, z = p.z - pz;
    double y;
    if (x + z <= 1.0) {
        const double y1 = g.at(px, pz), y2 = g.at(px + 1, pz), y3 = g.at(px, pz + 1);
        y = y1 + (y2 - y1) * x + (y3 - y1) * z;
    } else {
        const double y1 = g.at(px + 1, pz + 1), y2 = g.at(px, pz + 1), y3 = g.at(px + 1, pz);
        y = y1 + (y2 - y1) * (1.0 - x) + (y3 - y1) * (1.0 - z);
    }
    return p.y < y;
}

void HeightFieldShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    const HeightFieldData& g = *data;
    const double W = g.w - 1, H = g.h - 1;
    // the footprint [0, W] x [0, H]
    double fa = -kInf, fb = kInf;
    for (int a : {0, 2}) {
        const double ext = a == 0 ? W : H;
        if (d[a] == 0.0) {
            if (o[a] < 0.0 || o[a] >= ext) return;
            continue;
        }
        double t0 = (0.0 - o[a]) / d[a], t1 = (ext - o[a]) / d[a];
        if (t0 > t1) std::swap(t0, t1);
        fa = std::max(fa, t0);
        fb = std::min(fb, t1);
    }
    if (!(fa < fb)) return;
    std::vector<Crossing>& xs = tl_crossings;
    xs.clear();
    const bool vertical = d.x == 0.0 && d.z == 0.0;
    if (std::isfinite(fa)) xs.push_back({fa, -1});
    if (std::isfinite(fb)) xs.push_back({fb, -1});
    // the ray's part between the floor and the top of the box
    double ta = fa, tb = fb;
    if (d.y != 0.0) {
        const double tw = (g.water - o.y) / d.y;
        if (tw > fa && tw < fb) xs.push_back({tw, -1});
        double y0 = tw, y1 = (g.top - o.y) / d.y;
        if (y0 > y1) std::swap(y0, y1);
        ta = std::max(ta, y0);
        tb = std::min(tb, y1);
    } else if (o.y < g.water || o.y > g.top) {
        ta = kInf;
    }
    auto add_surface = [&](double t) {
        if (o.y + t * d.y >= g.water) xs.push_back({t, 0});
    };
    if (vertical) {
        // one column: the surface height at (o.x, o.z)
        if (d.y != 0.0) {
            const int px = std::min(int(o.x), g.w - 2), pz = std::min(int(o.z), g.h - 2);
            const double x = o.x - px, z = o.z - pz;
            double y;
            if (x + z <= 1.0)
                y = g.at(px, pz) + (g.at(px + 1, pz) - g.at(px, pz)) * x + (g.at(px, pz + 1) - g.at(px, pz)) * z;
            else
                y = g.at(px + 1, pz + 1) + (g.at(px, pz + 1) - g.at(px + 1, pz + 1)) * (1.0 - x) +
                    (g.at(px + 1, pz) - g.at(px + 1, pz + 1)) * (1.0 - z);
            if (y >= g.water) xs.push_back({(y - o.y) / d.y, 0});
        }
    } else if (ta < tb) {
        const int B = HeightFieldData::kBlock;
        bool have_prev = false;
        double fprev = 0.0;
        auto cell = [&](int ix, int iz, double t0, double t1) {
            const double y1 = g.at(ix, iz), y2 = g.at(ix + 1, iz), y3 = g.at(ix, iz + 1), y4 = g.at(ix + 1, iz + 1);
            // the diagonal x + z = ix + iz + 1 splits the cell's range
            double tm = kInf;
            const double sd = d.x + d.z;
            if (sd != 0.0) tm = (double(ix + iz + 1) - o.x - o.z) / sd;
            double cuts[3] = {t0, t1, t1};
            int nc = 2;
            if (tm > t0 && tm < t1) {
                cuts[1] = tm;
                cuts[2] = t1;
                nc = 3;
            }
            for (int k = 0; k + 1 < nc; ++k) {
                const double a = cuts[k], b = cuts[k + 1];
                const double mid = 0.5 * (a + b);
                const bool lower = (o.x + mid * d.x - ix) + (o.z + mid * d.z - iz) <= 1.0;
                auto f = [&](double t) {
                    const double x = o.x + t * d.x - ix, z = o.z + t * d.z - iz;
                    const double s = lower ? y1 + (y2 - y1) * x + (y3 - y1) * z
                                           : y4 + (y3 - y4) * (1.0 - x) + (y2 - y4) * (1.0 - z);
                    return o.y + t * d.y - s;
                };
                const double va = have_prev ? fprev : f(a);
                const double vb = f(b);
                if ((va >= 0.0) != (vb >= 0.0)) {
                    double t = va == vb ? a : a + (b - a) * (va / (va - vb));
                    t = std::clamp(t, a, b);
                    add_surface(t);
                }
                fprev = vb;
                have_prev = true;
            }
            return true;
        };
        grid_walk(o.x, o.z, d.x, d.z, ta, tb, double(B), g.bw, g.bh, [&](int bx, int bz, double t0, double t1) {
            const std::size_t bi = std::size_t(bz) * std::size_t(g.bw) + std::size_t(bx);
            const double ya = o.y + t0 * d.y, yb = o.y + t1 * d.y;
            const double pad = 1e-9 * (std::abs(ya) + std::abs(yb) + 1.0);
            if (std::max(ya, yb) + pad < g.bmin[bi] || std::min(ya, yb) - pad > g.bmax[bi]) {
                have_prev = false;
                return true;
            }
            const int nx = std::min(B, g.w - 1 - bx * B), nz = std::min(B, g.h - 1 - bz * B);
            grid_walk(o.x - bx * B, o.z - bz * B, d.x, d.z, t0, t1, 1.0, nx, nz,
                      [&](int ix, int iz, double a, double b) { return cell(bx * B + ix, bz * B + iz, a, b); });
            return true;
        });
    }
    spans_from_crossings(xs.data(), int(xs.size()), leaf, o, d, 0.0, wlo, whi, true, vertical,
                         [&](const Vec3& p) { return inside(p); }, [](const Crossing& c, bool) { return c.part; }, out);
}

Vec3 HeightFieldShape::normal(const Vec3& p, int, Vec2&) const {
    const HeightFieldData& g = *data;
    const int px = std::clamp(int(p.x), 0, g.w - 2), pz = std::clamp(int(p.z), 0, g.h - 2);
    const double x = std::clamp(p.x - px, 0.0, 1.0), z = std::clamp(p.z - pz, 0.0, 1.0);
    if (g.smooth) {
        // as POV-Ray: each corner's normal carried to world space and normalised there, then
        // blended bilinearly; returned in grid units (the leaf's normal map carries it out)
        auto vn = [&](int a, int b) {
            const Vec3 n = to_world * g.vertex_normals[std::size_t(b) * std::size_t(g.w) + std::size_t(a)];
            const double l = glm::length(n);
            return l > 0.0 ? n / l : n;
        };
        const double u = 1.0 - x, v = 1.0 - z;
        const Vec3 n = v * (u * vn(px, pz) + x * vn(px + 1, pz)) + z * (u * vn(px, pz + 1) + x * vn(px + 1, pz + 1));
        return from_world * n;
    }
    if (x + z <= 1.0) {
        const double y1 = g.at(px, pz), y2 = g.at(px + 1, pz), y3 = g.at(px, pz + 1);
        return Vec3(y1 - y2, 1.0, y1 - y3);
    }
    const double y1 = g.at(px + 1, pz + 1), y2 = g.at(px, pz + 1), y3 = g.at(px + 1, pz);
    return Vec3(y2 - y1, 1.0, y3 - y1);
}

AABB HeightFieldShape::bounds() const {
    return AABB{Vec3(0.0, -kInf, 0.0), Vec3(double(data->w - 1), data->top, double(data->h - 1))};
}
bool HeightFieldShape::solid() const { return true; }

}  // namespace pov::trace
