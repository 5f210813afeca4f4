#pragma once
// POV-Ray 3.7's solid noise, reproduced value for value (docs/povray-noise.md): the hashed
// lattice noise of POV-Ray 3.7 source/backend/texture/texture.cpp (OriNoise, OriDNoise), the
// Perlin gradient noise of noise_generator 3 (SolidNoise), fractal turbulence (Turbulence,
// DTurbulence), the cell hash (Hash3d, texture.h) with the table of pattern random numbers
// (PatternRands, pattern.cpp), the waves/ripples source table (Initialize_Waves) and the wave
// helpers (cycloidal, Triangle_Wave).
//
// Every table is built at compile time (constexpr): no initialisation, no locks, no state;
// every function is pure and thread-safe.
#include <vector>

#include "scene/math.hpp"

namespace pov::tex {

// POV-Ray's noise_generator values. The global default is 2 (1 for #version < 3.5); a
// pattern's noise_generator 0 means "the global one" and must be resolved by the caller.
inline constexpr int kNoiseOriginal = 1;
inline constexpr int kNoiseRangeCorrected = 2;
inline constexpr int kNoisePerlin = 3;

// POV-Ray Noise(): generator 1 (original lattice noise), 2 (the same, range-corrected;
// POV-Ray's default) or 3 (Perlin gradient noise). Result clamped to [0,1]. Any generator
// other than 2 and 3 behaves as 1, as in POV-Ray.
double noise(const Vec3& p, int generator);

// POV-Ray DNoise(): vector noise on the original lattice (whatever the generator), not
// clamped; components roughly in [-1.5, 1.5].
Vec3 dnoise(const Vec3& p);

// Fractal-sum parameters (POV-Ray's TURB: octaves, omega, lambda). POV-Ray stores omega and
// lambda in single precision: turbulence() and dturbulence() round them to float themselves,
// so pass the values as parsed. octaves is used as given (POV-Ray's parser clamps it to
// 1..10); fewer than 1 octave gives the first term only, as in POV-Ray.
struct Turbulence {
    int octaves = 6;
    double omega = 0.5;
    double lambda = 2.0;
};

// POV-Ray Turbulence(): n(p) + sum_{i=1}^{octaves-1} omega^i n(lambda^i p). For generators
// 2 and 3 each term is 2*Noise-0.5, the first one clamped to [0,1]. Not clamped overall.
double turbulence(const Vec3& p, const Turbulence& t, int generator);

// POV-Ray DTurbulence(): sum_{i=0}^{octaves-1} omega^i DNoise(lambda^i p).
Vec3 dturbulence(const Vec3& p, const Turbulence& t);

// POV-Ray Hash3d(a, b, c): the noise permutation applied three times to the low 12 bits of
// each argument (two's complement bits for negative values). Result in 0..4095.
int hash3d(int a, int b, int c);

// POV-Ray PatternRands(index) (= WarpRands): outputs of mt19937 with its default seed 5489,
// divided by 2^32, 32768 of them; index taken mod 32768. Result in [0,1).
double pattern_rand(int index);

// POV-Ray's sine wave helper cycloidal(v) = sin(2*pi*v), computed through v's fractional
// part exactly as POV-Ray does (odd in v).
double cycloidal(double v);

// POV-Ray Triangle_Wave(v): 2f for f < 0.5, 2(1-f) otherwise, f = v's fractional part.
double triangle_wave(double v);

// The waves/ripples sources and frequencies of POV-Ray's Initialize_Waves for
// number_of_waves = n (global_settings, default 10): source i is the normalised
// DNoise(<i,0,0>); frequency i comes from POV-Ray's LCG seeded with -560851967. Entry i does
// not depend on n. n < 0 is taken as 0.
inline constexpr int kDefaultNumberOfWaves = 10;
struct WaveTable {
    std::vector<Vec3> sources;
    std::vector<double> frequencies;
};
WaveTable make_wave_table(int n = kDefaultNumberOfWaves);

// Raw parts, exposed for tests and special normals.
// The original lattice sum before any offset, scaling or clamping (in about [-1.05, 0.99]).
double lattice_noise_raw(const Vec3& p);
// Perlin gradient noise before noise_generator 3's scaling (about [-0.6, 0.6]).
double perlin_noise_raw(const Vec3& p);
// Entry i (0..266) of POV-Ray's RTable of lattice constants.
double rtable(int i);
// Entry i (0..8191) of POV-Ray's 8192-entry noise hash table (two copies of a permutation
// of 0..4095).
int hash_table(int i);

}  // namespace pov::tex
