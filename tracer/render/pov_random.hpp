#pragma once
// POV-Ray 3.7's deterministic "random" numbers for sampling, reproduced value for value so
// that focal blur and jittered anti-aliasing pick the same sample positions as POV-Ray
// (docs/povray-3.7.md §5): a 4096-entry permutation (the noise hash table, shuffled by POV-Ray's
// linear congruential generator from seed 0) and a 256-entry jitter table indexed through
// it. Everything is a pure function of its arguments: no state, thread-safe.

namespace pov::trace::povrand {

// Entry (v mod 4096) of POV-Ray's permutation of 0..4095 (its PseudoRandom(v)); v may be
// negative (two's complement bits, as POV-Ray masks them).
int permutation(int v);

// POV-Ray's Jitter2d for a real position: two values in [-0.5, 0.5], a function of
// int(x * 1021), int(y * 1019) (jx) and int(x * 1019), int(y * 1021) (jy).
void jitter2d(double x, double y, double& jx, double& jy);

// The seed POV-Ray's focal blur derives from a sample position (TraceRayWithFocalBlur).
inline int focal_seed(double x, double y) {
    return int(x * 313.0 + 11.0) + int(y * 311.0 + 17.0);
}

}  // namespace pov::trace::povrand
