#pragma once
// Deterministic random numbers: every stream is seeded from image-plane coordinates, so a
// sample gives the same value whichever thread or tile traces it (no shared generator).
#include <cstdint>
#include <cstring>

namespace pov::trace {

// SplitMix64 finaliser (Steele, Lea, Flood 2014): a cheap, well-mixed 64-bit hash.
inline uint64_t mix64(uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

inline uint64_t bits_of(double v) {
    if (v == 0.0) v = 0.0;  // -0 and +0 hash alike
    uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

inline uint64_t hash_position(double x, double y, uint64_t salt) {
    return mix64(mix64(mix64(bits_of(x)) ^ bits_of(y)) ^ salt);
}

class Rng {
public:
    explicit Rng(uint64_t seed = 0) : state_(seed) {}
    // Uniform in [0, 1).
    double next() {
        state_ += 0x9e3779b97f4a7c15ull;
        return static_cast<double>(mix64(state_) >> 11) * (1.0 / 9007199254740992.0);
    }

private:
    uint64_t state_;
};

// A jitter pair in [-0.5, 0.5)^2 for an image-plane position (stands in for POV-Ray's
// table-driven Jitter2d, which cannot be reproduced bit for bit anyway).
inline void jitter2d(double x, double y, uint64_t salt, double& jx, double& jy) {
    Rng r(hash_position(x, y, salt));
    jx = r.next() - 0.5;
    jy = r.next() - 0.5;
}

}  // namespace pov::trace
