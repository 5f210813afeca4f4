// POV-Ray 3.7 noise, turbulence and their tables; see noise.hpp and docs/povray-noise.md.
#include "tracer/texture/noise.hpp"
#include "tracer/texture/constants.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

namespace pov::tex {

namespace {

// POV-Ray's linear congruential generator (texture.cpp): state = state * 1812433253 + 12345
// in 32 bits; the drawn number is bits 16..30 of the new state (0..32767).
struct Lcg {
    uint32_t state;
    constexpr int next() {
        state = state * 1812433253u + 12345u;
        return int((state >> 16) & 0x7fffu);
    }
};

// ---- The hash table (InitTextureTable): a permutation of 0..4095 made by swapping entry i
// (from 4095 down to 0) with entry next() % 4096 of the generator seeded with 0, stored twice
// so that an index up to 8191 needs no mask.
constexpr std::array<uint16_t, 8192> make_hash_table() {
    std::array<uint16_t, 8192> h{};
    for (int i = 0; i < 4096; ++i) h[i] = uint16_t(i);
    Lcg rng{0};
    for (int i = 4095; i >= 0; --i) {
        const int j = rng.next() % 4096;
        std::swap(h[i], h[j]);
    }
    for (int i = 0; i < 4096; ++i) h[4096 + i] = h[i];
    return h;
}
constexpr std::array<uint16_t, 8192> kHash = make_hash_table();

// ---- RTable: 267 constants of the lattice noise, as POV-Ray lists them (six significant
// digits). Each is the CRC-16/ARC of the 24 big-endian bytes of three copies of the double
// i * 0.12345, mapped to [-1,1] by crc * 2 / 65535 - 1 and printed with %g; the unit test
// checks every entry against that derivation.
constexpr double kRTable[267] = {
    -1, 0.604974, -0.937102, 0.414115, 0.576226, -0.0161593,
    0.432334, 0.103685, 0.590539, 0.0286412, 0.46981, -0.84622,
    -0.0734112, -0.304097, -0.40206, -0.210132, -0.919127, 0.652033,
    -0.83151, -0.183948, -0.671107, 0.852476, 0.043595, -0.404532,
    0.75494, -0.335653, 0.618433, 0.605707, 0.708583, -0.477195,
    0.899474, 0.490623, 0.221729, -0.400381, -0.853727, -0.932586,
    0.659113, 0.961303, 0.325948, -0.750851, 0.842466, 0.734401,
    -0.649866, 0.394491, -0.466056, -0.434073, 0.109026, 0.0847028,
    -0.738857, 0.241505, 0.16228, -0.71426, -0.883665, -0.150408,
    -0.90396, -0.686549, -0.785214, 0.488548, 0.0246433, 0.142473,
    -0.602136, 0.375845, -0.00779736, 0.498955, -0.268147, 0.856382,
    -0.386007, -0.596094, -0.867735, -0.570977, -0.914366, 0.28896,
    0.672206, -0.233783, 0.94815, 0.895262, 0.343252, -0.173388,
    -0.767971, -0.314748, 0.824308, -0.342092, 0.721431, -0.24004,
    -0.63653, 0.553277, 0.376272, 0.158984, -0.452659, 0.396323,
    -0.420676, -0.454154, 0.122179, 0.295857, 0.0664225, -0.202075,
    -0.724788, 0.453513, 0.224567, -0.908812, 0.176349, -0.320516,
    -0.697139, 0.742702, -0.900786, 0.471489, -0.133532, 0.119127,
    -0.889769, -0.23183, -0.669673, -0.046891, -0.803433, -0.966735,
    0.475578, -0.652644, 0.0112459, -0.730007, 0.128283, 0.145647,
    -0.619318, 0.272023, 0.392966, 0.646418, -0.0207675, -0.315908,
    0.480797, 0.535668, -0.250172, -0.83093, -0.653773, -0.443809,
    0.119982, -0.897642, 0.89453, 0.165789, 0.633875, -0.886839,
    0.930877, -0.537194, 0.587732, 0.722011, -0.209461, -0.0424659,
    -0.814267, -0.919432, 0.280262, -0.66302, -0.558099, -0.537469,
    -0.598779, 0.929656, -0.170794, -0.537163, 0.312581, 0.959442,
    0.722652, 0.499931, 0.175616, -0.534874, -0.685115, 0.444999,
    0.17171, 0.108202, -0.768704, -0.463828, 0.254231, 0.546014,
    0.869474, 0.875212, -0.944427, 0.130724, -0.110185, 0.312184,
    -0.33138, -0.629206, 0.0606546, 0.722866, -0.0979477, 0.821561,
    0.0931258, -0.972808, 0.0318151, -0.867033, -0.387228, 0.280995,
    -0.218189, -0.539178, -0.427359, -0.602075, 0.311971, 0.277974,
    0.773159, 0.592493, -0.0331884, -0.630854, -0.269947, 0.339132,
    0.581079, 0.209461, -0.317433, -0.284993, 0.181323, 0.341634,
    0.804959, -0.229572, -0.758907, -0.336721, 0.605463, -0.991272,
    -0.0188754, -0.300191, 0.368307, -0.176135, -0.3832, -0.749569,
    0.62356, -0.573938, 0.278309, -0.971313, 0.839994, -0.830686,
    0.439078, 0.66128, 0.694514, 0.0565042, 0.54342, -0.438804,
    -0.0228428, -0.687068, 0.857267, 0.301991, -0.494255, -0.941039,
    0.775509, 0.410575, -0.362081, -0.671534, -0.348379, 0.932433,
    0.886442, 0.868681, -0.225666, -0.062211, -0.0976425, -0.641444,
    -0.848112, 0.724697, 0.473503, 0.998749, 0.174701, 0.559625,
    -0.029099, -0.337392, -0.958129, -0.659785, 0.236042, -0.246937,
    0.659449, -0.027512, 0.821897, -0.226215, 0.0181735, 0.500481,
    -0.420127, -0.427878, 0.566186,
};

// ---- The gradient noise tables (InitSolidNoise): 2048 unit gradients, then a permutation of
// 0..2047, both drawn from one generator seeded with 1, and both copied once more (2050
// entries each) so that no index needs a mask.
constexpr int kEntries = 2048;

struct GradientTables {
    std::array<int, 2 * (kEntries + 1)> perm{};
    std::array<Vec3, 2 * (kEntries + 1)> grad{};
};

GradientTables make_gradient_tables() {
    GradientTables t;
    Lcg rng{1};
    for (int i = 0; i < kEntries; ++i) {
        Vec3 v;
        double s;
        do {
            for (int j = 0; j < 3; ++j) v[j] = double((rng.next() % (2 * kEntries)) - kEntries) / double(kEntries);
            s = v.x * v.x + v.y * v.y + v.z * v.z;
        } while (s > 1.0 || s < 1.0e-5);
        s = 1.0 / std::sqrt(s);
        t.grad[i] = Vec3(v.x * s, v.y * s, v.z * s);
    }
    // Entry 2048 takes part in the shuffle with its initial value 0, as in POV-Ray.
    for (int i = 0; i < kEntries; ++i) t.perm[i] = i;
    for (int i = kEntries; i > 0; i -= 2) {
        const int k = t.perm[i];
        const int j = rng.next() % kEntries;
        t.perm[i] = t.perm[j];
        t.perm[j] = k;
    }
    // Copied in place, in this order (entry 2048 is overwritten by entry 0 first).
    for (int i = 0; i < kEntries + 2; ++i) {
        t.perm[kEntries + i] = t.perm[i];
        t.grad[kEntries + i] = t.grad[i];
    }
    return t;
}

// The pattern random numbers (PatternRands): mt19937 with its default seed, each output / 2^32.
constexpr int kPatternRands = 32768;
std::array<double, kPatternRands> make_pattern_rands() {
    std::array<double, kPatternRands> r{};
    std::mt19937 gen(5489u);
    for (auto& v : r) v = double(gen()) / 4294967296.0;
    return r;
}

// Built once before main (namespace-scope statics, no guard on any call). Nothing may call
// noise() from another file's static initialiser.
const GradientTables kGradient = make_gradient_tables();
const std::array<double, kPatternRands> kRands = make_pattern_rands();

// (int)x as the x86-64 conversion POV-Ray is built with does it: out-of-range values and
// NaN give INT_MIN (C++ leaves them undefined).
inline int to_int(double x) {
    if (!(x > -2147483649.0 && x < 2147483648.0)) return INT_MIN;
    return int(x);
}

inline double scurve(double t) { return t * t * (3.0 - 2.0 * t); }

// One axis of the original lattice: the lattice index (POV-Ray's "JB fix": the integer below
// x, with negative values taken down by 1 - EPSILON before truncating, offset by 10000 and
// masked to 12 bits) and the offset of x from that integer.
struct LatticeAxis {
    int i;
    double f;
};
inline LatticeAxis lattice_axis(double x) {
    const int t = x >= 0.0 ? to_int(x) : to_int(x - (1.0 - 1.0e-10));
    return {int((uint32_t(t) + 10000u) & 0xfffu), x - double(t)};
}

// The eight corners share the same setup in Noise and DNoise.
struct Lattice {
    double fx, fy, fz;              // offsets from the low corner
    double gx, gy, gz;              // offsets from the high corner (f - 1)
    double sx, sy, sz, tx, ty, tz;  // s-curve weights and their complements
    int hxy[2][2];                  // Hash2d of the four (x, y) columns
    int iz;
};

inline Lattice make_lattice(const Vec3& p) {
    const LatticeAxis ax = lattice_axis(p.x), ay = lattice_axis(p.y), az = lattice_axis(p.z);
    Lattice l;
    l.fx = ax.f; l.fy = ay.f; l.fz = az.f;
    l.gx = l.fx - 1; l.gy = l.fy - 1; l.gz = l.fz - 1;
    l.sx = scurve(l.fx); l.sy = scurve(l.fy); l.sz = scurve(l.fz);
    l.tx = 1 - l.sx; l.ty = 1 - l.sy; l.tz = 1 - l.sz;
    for (int dx = 0; dx < 2; ++dx)
        for (int dy = 0; dy < 2; ++dy) l.hxy[dx][dy] = kHash[kHash[ax.i + dx] ^ (ay.i + dy)];
    l.iz = az.i;
    return l;
}

// The RTable slot of corner (column hash h, z index iz): k, with the corner's constant
// 0.5 * R[k] and slopes R[k+1], R[k+2], R[k+3].
inline int rslot(int h, int iz) { return kHash[h ^ iz] & 0xff; }

// One corner's term, with POV-Ray's order of operations (INCRSUMP).
inline double corner(int k, double w, double x, double y, double z) {
    return w * (((kRTable[k] * 0.5 + kRTable[k + 1] * x) + kRTable[k + 2] * y) + kRTable[k + 3] * z);
}

inline double lerp(double t, double a, double b) { return a + t * (b - a); }

// One axis of the gradient noise (SetupSolidNoise): the point is shifted by a large odd
// constant (so that its fractional part keeps only ~1e-9 precision, as in POV-Ray).
struct GradientAxis {
    int b0, b1;
    double r0, r1;
};
inline GradientAxis gradient_axis(double x) {
    const double t = x + 10000000.023157213;
    const int it = to_int(std::floor(t));
    GradientAxis a;
    a.b0 = it & (kEntries - 1);
    a.b1 = (a.b0 + 1) & (kEntries - 1);
    a.r0 = t - double(it);
    a.r1 = a.r0 - 1.0;
    return a;
}

inline double dot_at(const Vec3& g, double rx, double ry, double rz) { return rx * g.x + ry * g.y + rz * g.z; }

}  // namespace

double lattice_noise_raw(const Vec3& p) {
    const Lattice l = make_lattice(p);
    const double txty = l.tx * l.ty, sxty = l.sx * l.ty, txsy = l.tx * l.sy, sxsy = l.sx * l.sy;
    const int z0 = l.iz, z1 = l.iz + 1;
    double sum = corner(rslot(l.hxy[0][0], z0), txty * l.tz, l.fx, l.fy, l.fz);
    sum += corner(rslot(l.hxy[1][0], z0), sxty * l.tz, l.gx, l.fy, l.fz);
    sum += corner(rslot(l.hxy[0][1], z0), txsy * l.tz, l.fx, l.gy, l.fz);
    sum += corner(rslot(l.hxy[1][1], z0), sxsy * l.tz, l.gx, l.gy, l.fz);
    sum += corner(rslot(l.hxy[0][0], z1), txty * l.sz, l.fx, l.fy, l.gz);
    sum += corner(rslot(l.hxy[1][0], z1), sxty * l.sz, l.gx, l.fy, l.gz);
    sum += corner(rslot(l.hxy[0][1], z1), txsy * l.sz, l.fx, l.gy, l.gz);
    sum += corner(rslot(l.hxy[1][1], z1), sxsy * l.sz, l.gx, l.gy, l.gz);
    return sum;
}

double perlin_noise_raw(const Vec3& p) {
    const auto& P = kGradient.perm;
    const auto& G = kGradient.grad;
    const GradientAxis x = gradient_axis(p.x), y = gradient_axis(p.y), z = gradient_axis(p.z);
    const int i = P[x.b0], j = P[x.b1];
    const int b00 = P[i + y.b0], b10 = P[j + y.b0], b01 = P[i + y.b1], b11 = P[j + y.b1];
    const double sx = scurve(x.r0), sy = scurve(y.r0), sz = scurve(z.r0);

    double u = dot_at(G[b00 + z.b0], x.r0, y.r0, z.r0);
    double v = dot_at(G[b10 + z.b0], x.r1, y.r0, z.r0);
    double a = lerp(sx, u, v);
    u = dot_at(G[b01 + z.b0], x.r0, y.r1, z.r0);
    v = dot_at(G[b11 + z.b0], x.r1, y.r1, z.r0);
    double b = lerp(sx, u, v);
    const double c = lerp(sy, a, b);

    u = dot_at(G[b00 + z.b1], x.r0, y.r0, z.r1);
    v = dot_at(G[b10 + z.b1], x.r1, y.r0, z.r1);
    a = lerp(sx, u, v);
    u = dot_at(G[b01 + z.b1], x.r0, y.r1, z.r1);
    v = dot_at(G[b11 + z.b1], x.r1, y.r1, z.r1);
    b = lerp(sx, u, v);
    const double d = lerp(sy, a, b);
    return lerp(sz, c, d);
}

double noise(const Vec3& p, int generator) {
    double sum;
    if (generator == kNoisePerlin) {
        // POV-Ray's correction for the bias of its gradient tables.
        sum = 0.5 * (1.59 * perlin_noise_raw(p) + 0.985);
    } else if (generator == kNoiseRangeCorrected) {
        // Maps the lattice sum's range, about [-1.05242, 0.988997], onto [0,1].
        sum = lattice_noise_raw(p);
        sum += 1.05242;
        sum *= 0.48985582;
    } else {
        sum = lattice_noise_raw(p) + 0.5;
    }
    if (sum < 0.0) sum = 0.0;
    if (sum > 1.0) sum = 1.0;
    return sum;
}

Vec3 dnoise(const Vec3& p) {
    const Lattice l = make_lattice(p);
    const double txty = l.tx * l.ty, sxty = l.sx * l.ty, txsy = l.tx * l.sy, sxsy = l.sx * l.sy;
    const int z0 = l.iz, z1 = l.iz + 1;
    Vec3 r(0.0);
    // POV-Ray's corner order for DNoise; the three components use consecutive groups of four
    // constants (R[k..k+3], R[k+4..k+7], R[k+8..k+11]).
    auto add = [&](bool first, int h, int iz, double w, double x, double y, double z) __attribute__((always_inline)) {
        const int k = rslot(h, iz);
        const double cx = corner(k, w, x, y, z), cy = corner(k + 4, w, x, y, z), cz = corner(k + 8, w, x, y, z);
        if (first) {
            r = Vec3(cx, cy, cz);
        } else {
            r.x += cx; r.y += cy; r.z += cz;
        }
    };
    add(true, l.hxy[0][0], z0, txty * l.tz, l.fx, l.fy, l.fz);
    add(false, l.hxy[1][0], z0, sxty * l.tz, l.gx, l.fy, l.fz);
    add(false, l.hxy[1][1], z0, sxsy * l.tz, l.gx, l.gy, l.fz);
    add(false, l.hxy[0][1], z0, txsy * l.tz, l.fx, l.gy, l.fz);
    add(false, l.hxy[0][1], z1, txsy * l.sz, l.fx, l.gy, l.gz);
    add(false, l.hxy[1][1], z1, sxsy * l.sz, l.gx, l.gy, l.gz);
    add(false, l.hxy[1][0], z1, sxty * l.sz, l.gx, l.fy, l.gz);
    add(false, l.hxy[0][0], z1, txty * l.sz, l.fx, l.fy, l.gz);
    return r;
}

double turbulence(const Vec3& p, const Turbulence& t, int generator) {
    // POV-Ray keeps omega and lambda as float (TURB's Lambda, Omega are SNGL).
    const double lambda = double(float(t.lambda)), omega = double(float(t.omega));
    const bool scaled = generator > 1;
    double value = noise(p, generator);
    if (scaled) value = std::min(std::max(2.0 * value - 0.5, 0.0), 1.0);
    double l = lambda, o = omega;
    for (int i = 2; i <= t.octaves; ++i) {
        const Vec3 q(p.x * l, p.y * l, p.z * l);
        const double n = noise(q, generator);
        value += scaled ? o * (2.0 * n - 0.5) : o * n;
        if (i < t.octaves) {
            l *= lambda;
            o *= omega;
        }
    }
    return value;
}

Vec3 dturbulence(const Vec3& p, const Turbulence& t) {
    const double lambda = double(float(t.lambda)), omega = double(float(t.omega));
    Vec3 r = dnoise(p);
    double l = lambda, o = omega;
    for (int i = 2; i <= t.octaves; ++i) {
        const Vec3 v = dnoise(Vec3(p.x * l, p.y * l, p.z * l));
        r.x += o * v.x;
        r.y += o * v.y;
        r.z += o * v.z;
        if (i < t.octaves) {
            l *= lambda;
            o *= omega;
        }
    }
    return r;
}

int hash3d(int a, int b, int c) {
    return kHash[kHash[kHash[a & 0xfff] ^ (b & 0xfff)] ^ (c & 0xfff)];
}

double pattern_rand(int index) { return kRands[unsigned(index) & (kPatternRands - 1)]; }

namespace {
}

double cycloidal(double v) {
    // The fractional part goes through * 50000 / 50000 as in POV-Ray (a no-op but for
    // rounding).
    if (v >= 0.0) return std::sin(((v - std::floor(v)) * 50000.0) / 50000.0 * kTwoPi);
    return 0.0 - std::sin(((0.0 - (v + std::floor(0.0 - v))) * 50000.0) / 50000.0 * kTwoPi);
}

double triangle_wave(double v) {
    const double f = v >= 0.0 ? v - std::floor(v) : v + 1.0 + std::floor(std::fabs(v));
    return f >= 0.5 ? 2.0 * (1.0 - f) : 2.0 * f;
}

WaveTable make_wave_table(int n) {
    WaveTable w;
    if (n < 0) n = 0;
    w.sources.reserve(size_t(n));
    w.frequencies.reserve(size_t(n));
    Lcg rng{uint32_t(-560851967)};
    for (int i = 0; i < n; ++i) {
        const Vec3 d = dnoise(Vec3(double(i), 0.0, 0.0));
        const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        w.sources.push_back(len != 0.0 ? Vec3(d.x / len, d.y / len, d.z / len) : d);
        w.frequencies.push_back(double(rng.next()) * 0.000030518509476 + 0.01);
    }
    return w;
}

double rtable(int i) { return kRTable[i]; }
int hash_table(int i) { return kHash[i]; }

}  // namespace pov::tex
