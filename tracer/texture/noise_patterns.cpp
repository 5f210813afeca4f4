// The patterns built on POV-Ray's noise (tracer/texture/noise.hpp), and the closed-form
// normals. Formulas from POV-Ray 3.7 source/backend/pattern/pattern.cpp (<name>_pattern)
// and source/backend/texture/normal.cpp (bumps, dents, wrinkles, ripples, waves, quilted).
#include <algorithm>
#include <array>
#include <cmath>

#include "tracer/texture/noise.hpp"
#include "tracer/texture/constants.hpp"
#include "tracer/texture/pattern_funcs.hpp"

namespace pov::tex {

namespace {

Turbulence turb_of(const PatternEval& pat) {
    return Turbulence{pat.turb.octaves, pat.turb.omega, pat.turb.lambda};
}

// The waves/ripples sources (global_settings number_of_waves: POV-Ray's default 10).
const WaveTable& waves_table() {
    static const WaveTable t = make_wave_table(kDefaultNumberOfWaves);
    return t;
}

// The 81 cubes within a "knight move" of the centre cube, in POV-Ray's order
// (InitialiseCrackleCubeTable): offsets in -2..2 with at most one component of size 2.
struct CubeTable {
    std::array<std::array<int, 3>, 81> o{};
    CubeTable() {
        int k = 0;
        for (int x = -2; x <= 2; ++x)
            for (int y = -2; y <= 2; ++y)
                for (int z = -2; z <= 2; ++z)
                    if ((std::abs(x) == 2) + (std::abs(y) == 2) + (std::abs(z) == 2) <= 1) o[k++] = {x, y, z};
    }
};
const CubeTable kCubes;

// The random point of unit cube c (POV-Ray's IntPickInCube).
Vec3 cube_point(int x, int y, int z) {
    const int seed = hash3d(x & 0xFFF, y & 0xFFF, z & 0xFFF);
    return {x + pattern_rand(seed), y + pattern_rand(seed + 1), z + pattern_rand(seed + 2)};
}

double crackle_distance(const Vec3& d, double metric) {
    if (metric == 2.0) return d.x * d.x + d.y * d.y + d.z * d.z;
    if (metric == 1.0) return std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
    return std::pow(std::abs(d.x), metric) + std::pow(std::abs(d.y), metric) + std::pow(std::abs(d.z), metric);
}
}  // namespace

double raw_agate(const Vec3& p, const PatternEval& pat) {
    const double t = pat.agate_turb * turbulence(p, turb_of(pat), pat.noise_generator);
    double v = 0.5 * (cycloidal(1.3 * t + 1.1 * p.z) + 1.0);
    if (v < 0.0) return 0.0;
    return std::pow(std::min(1.0, v), 0.77);
}

double raw_bozo(const Vec3& p, const PatternEval& pat) { return noise(p, pat.noise_generator); }
double raw_spotted(const Vec3& p, const PatternEval& pat) { return noise(p, pat.noise_generator); }
double raw_bumps(const Vec3& p, const PatternEval& pat) { return noise(p, pat.noise_generator); }

double raw_cells(const Vec3& p, const PatternEval&) {
    return std::min(pattern_rand(hash3d(int(std::floor(p.x + kEps)), int(std::floor(p.y + kEps)),
                                        int(std::floor(p.z + kEps)))),
                    1.0);
}

namespace {
// The 81 cube points around a unit cube, cached per thread (POV-Ray keeps a per-thread
// cache of them too, Crackle_Cache): neighbouring shading points mostly fall in the same few
// cubes. Direct-mapped by a hash of the cube; a slot holds one cube's points.
struct CrackleCache {
    static constexpr int kSlots = 32;
    struct Slot {
        int x = 0, y = 0, z = 0;
        bool valid = false;
        Vec3 pts[81];
    };
    Slot slots[kSlots];
    const Vec3* points(int fx, int fy, int fz) {
        const unsigned h = (unsigned(fx) * 73856093u) ^ (unsigned(fy) * 19349663u) ^ (unsigned(fz) * 83492791u);
        Slot& s = slots[h % kSlots];
        if (!s.valid || s.x != fx || s.y != fy || s.z != fz) {
            for (int i = 0; i < 81; ++i) s.pts[i] = cube_point(fx + kCubes.o[i][0], fy + kCubes.o[i][1], fz + kCubes.o[i][2]);
            s.x = fx;
            s.y = fy;
            s.z = fz;
            s.valid = true;
        }
        return s.pts;
    }
};
thread_local CrackleCache tl_crackle;
}  // namespace

double raw_crackle(const Vec3& p, const PatternEval& pat) {
    const double metric = pat.metric;
    const int fx = int(std::floor(p.x - kEps)), fy = int(std::floor(p.y - kEps)), fz = int(std::floor(p.z - kEps));
    const Vec3* pts = tl_crackle.points(fx, fy, fz);
    double m1 = crackle_distance(pts[0] - p, metric);
    double m2 = crackle_distance(pts[1] - p, metric);
    double m3 = crackle_distance(pts[2] - p, metric);
    int nearest = 0;
    if (m2 < m1) { std::swap(m1, m2); nearest = 1; }
    if (m3 < m1) { std::swap(m1, m3); nearest = 2; }
    if (m3 < m2) std::swap(m2, m3);
    for (int i = 3; i < 81; ++i) {
        const double s = crackle_distance(pts[i] - p, metric);
        if (s < m1) {
            m3 = m2;
            m2 = m1;
            m1 = s;
            nearest = i;
        } else if (s < m2) {
            m3 = m2;
            m2 = s;
        } else if (s < m3) {
            m3 = s;
        }
    }
    if (pat.offset != 0.0) {
        const double o = metric == 2.0 ? pat.offset * pat.offset
                                       : (metric == 1.0 ? pat.offset : std::pow(pat.offset, metric));
        m1 += o;
        m2 += o;
        m3 += o;
    }
    double t;
    const Vec3& f = pat.vec;
    if (pat.solid) t = noise(pts[nearest], pat.noise_generator);
    else if (metric == 2.0) t = f.x * std::sqrt(m1) + f.y * std::sqrt(m2) + f.z * std::sqrt(m3);
    else if (metric == 1.0) t = f.x * m1 + f.y * m2 + f.z * m3;
    else t = f.x * std::pow(m1, 1.0 / metric) + f.y * std::pow(m2, 1.0 / metric) + f.z * std::pow(m3, 1.0 / metric);
    return std::max(std::min(t, 1.0), 0.0);
}

double raw_dents(const Vec3& p, const PatternEval& pat) {
    const double n = noise(p, pat.noise_generator);
    return n * n * n;
}

double raw_facets(const Vec3&, const PatternEval&) { return 0.0; }  // a normal only

double raw_granite(const Vec3& p, const PatternEval& pat) {
    double v = 0.0, freq = 1.0;
    const Vec3 q = p * 4.0;
    for (int i = 0; i < 6; freq *= 2.0, ++i) {
        double t;
        if (pat.noise_generator == 1) {
            t = std::abs(0.5 - noise(q * freq, pat.noise_generator));
        } else {
            t = std::abs(1.0 - 2.0 * noise(q * freq, pat.noise_generator));
            if (t > 0.5) t = 0.5;
        }
        v += t / freq;
    }
    return v;
}

double raw_marble(const Vec3& p, const PatternEval& pat) {
    double t = 0.0;
    if (pat.has_turb_params) t = pat.turb.amount.x * turbulence(p, turb_of(pat), pat.noise_generator);
    return p.x + t;
}

double raw_ripples(const Vec3& p, const PatternEval& pat) {
    const WaveTable& w = pat.waves ? *pat.waves : waves_table();
    const std::size_t n = w.sources.size();
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        double len = glm::length(p - w.sources[i]);
        if (len == 0.0) len = 1.0;
        s += cycloidal(len * pat.frequency + pat.phase);
    }
    return 0.5 * (1.0 + s / double(n));
}

double raw_waves(const Vec3& p, const PatternEval& pat) {
    const WaveTable& w = pat.waves ? *pat.waves : waves_table();
    const std::size_t n = w.sources.size();
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        double len = glm::length(p - w.sources[i]);
        if (len == 0.0) len = 1.0;
        s += cycloidal(len * pat.frequency * w.frequencies[i] + pat.phase) / w.frequencies[i];
    }
    return 0.2 * (2.5 + s / double(n));
}

double raw_wood(const Vec3& p, const PatternEval& pat) {
    Vec3 q(0.0);
    if (pat.has_turb_params) {
        const Vec3 d = dturbulence(p, turb_of(pat));
        q.x = cycloidal((p.x + d.x) * pat.turb.amount.x);
        q.y = cycloidal((p.y + d.y) * pat.turb.amount.y);
    }
    q.x += p.x;
    q.y += p.y;
    return glm::length(q);
}

double raw_wrinkles(const Vec3& p, const PatternEval& pat) {
    const int gen = pat.noise_generator;
    auto term = [gen](const Vec3& q) {
        const double n = noise(q, gen);
        return gen > 1 ? std::min(std::max(n * 2.0 - 0.5, 0.0), 1.0) : n;
    };
    double value = term(p), lambda = 2.0, omega = 0.5;
    for (int i = 1; i < 10; ++i) {
        value += omega * term(p * lambda);
        lambda *= 2.0;
        omega *= 0.5;
    }
    return value / 2.0;
}

// ---- closed-form normals ------------------------------------------------------------------

void normal_bumps_fn(const Vec3& p, const PatternEval&, double amount, Vec3& n) { n += amount * dnoise(p); }

void normal_dents_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n) {
    const double v = noise(p, pat.noise_generator);
    n += (v * v * v * amount) * dnoise(p);
}

void normal_wrinkles_fn(const Vec3& p, const PatternEval&, double amount, Vec3& n) {
    Vec3 r(0.0);
    double scale = 1.0;
    for (int i = 0; i < 10; scale *= 2.0, ++i) {
        const Vec3 v = dnoise(p * scale);
        r += Vec3(std::abs(v.x / scale), std::abs(v.y / scale), std::abs(v.z / scale));
    }
    n += amount * r;
}

void normal_ripples_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n) {
    const WaveTable& w = pat.waves ? *pat.waves : waves_table();
    const double count = double(w.sources.size());
    for (const Vec3& s : w.sources) {
        const Vec3 d = p - s;
        double len = glm::length(d);
        if (len == 0.0) len = 1.0;
        const double sc = cycloidal(len * pat.frequency + pat.phase) * amount;
        n += (sc / (len * count)) * d;
    }
}

void normal_waves_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n) {
    const WaveTable& w = pat.waves ? *pat.waves : waves_table();
    const double count = double(w.sources.size());
    for (std::size_t i = 0; i < w.sources.size(); ++i) {
        const Vec3 d = p - w.sources[i];
        double len = glm::length(d);
        if (len == 0.0) len = 1.0;
        const double f = w.frequencies[i];
        const double sc = cycloidal(len * pat.frequency * f + pat.phase) * amount / f;
        n += (sc / (len * count)) * d;
    }
}

void normal_quilted_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n) {
    auto fl = [](double x) { return x >= 0.0 ? std::floor(x) : (0.0 - std::floor(0.0 - x) - 1.0); };
    Vec3 v(p.x - fl(p.x) - 0.5, p.y - fl(p.y) - 0.5, p.z - fl(p.z) - 0.5);
    const double t = glm::length(v);
    const double it = 1.0 - t;
    v *= (t * t * t + 3.0 * t * it * it * pat.c0 + 3.0 * t * t * it * pat.c1) * 1.154700538;
    n += amount * v;
}

// facets (normal.cpp, facets): the nearest random cube point (crackle's cubes) to the unit
// normal / size replaces the normal; with `coords c`, the search starts from the point / size
// and the normal is tilted by c times the part of DNoise(nearest point) across it. The bump
// size is not used. Metric 1 sums the signed differences, as POV-Ray does.
void normal_facets_fn(const Vec3& p, const PatternEval& pat, double, Vec3& n) {
    n = glm::normalize(n);
    const double scale = pat.facets_size < 1e-6 ? 1e6 : 1.0 / pat.facets_size;
    const Vec3 tv = (pat.facets_coords != 0.0 ? p : n) * scale;
    const double metric = pat.facets_metric;
    auto dist = [&](const Vec3& d) {
        if (metric == 2.0) return d.x * d.x + d.y * d.y + d.z * d.z;
        if (metric == 1.0) return d.x + d.y + d.z;
        return std::pow(std::abs(d.x), metric) + std::pow(std::abs(d.y), metric) + std::pow(std::abs(d.z), metric);
    };
    Vec3 best(0.0);
    double best_d = 0.0;
    for (int i = 0; i < 81; ++i) {
        // POV-Ray's PickInCube on tv + offset: the cube of floor(tv + offset - 1e-10)
        const Vec3 s(tv.x + kCubes.o[i][0], tv.y + kCubes.o[i][1], tv.z + kCubes.o[i][2]);
        const Vec3 c = cube_point(int(std::floor(s.x - kEps)), int(std::floor(s.y - kEps)), int(std::floor(s.z - kEps)));
        const double d = dist(c - tv);
        if (i == 0 || d < best_d) {
            best_d = d;
            best = c;
        }
    }
    if (pat.facets_coords != 0.0) {
        Vec3 pert = dnoise(best);
        pert -= n * glm::dot(pert, n);
        n += pat.facets_coords * pert;
    } else {
        n = best;
    }
}

}  // namespace pov::tex
