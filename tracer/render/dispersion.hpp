#pragma once
// Dispersion as POV-Ray 3.7 computes it (docs/photons.md "Dispersion"): a refraction whose
// two sides differ in `dispersion` splits the ray into `dispersion_samples` monochromatic
// rays, one per band of the 380..730 nm spectrum; band i refracts with
// eta_i = eta * D^(-(lambda_i - 555) / 350) and its colour is tinted by the band's hue; the
// result is the average. A monochromatic ray keeps its wavelength through every later
// reflection and refraction.
#include <cstdint>

#include "scene/color.hpp"
#include "tracer/render/interior_stack.hpp"

namespace pov::trace {

inline constexpr double kSpectralViolet = 380.0;
inline constexpr double kSpectralRed = 730.0;
inline constexpr double kSpectralWidth = kSpectralRed - kSpectralViolet;
inline constexpr double kSpectralCentre = (kSpectralViolet + kSpectralRed) / 2.0;

struct SpectralBand {
    // POV-Ray keeps these in single precision; so do we, for the same iors.
    float wavelength = float(kSpectralCentre);
    float bandwidth = float(kSpectralWidth);

    // Band `i` of `n` (0-based, violet first).
    static SpectralBand of(unsigned i, unsigned n);
    // eta for this wavelength from the nominal eta and dispersion ratio.
    double ior(double eta, double dispersion) const;
    // The band's colour: the mean of POV-Ray's hue curve over the band, scaled so that the
    // hues of n bands add up to about n times white.
    RGB hue() const;
};

// The hue curve integrated from 375 nm to `wavelength` (0 below, 1 at the red end), linear
// between POV-Ray's 5 nm table entries.
RGB spectral_hue_integral(double wavelength);

// The dispersion ratio across a surface of the medium `key` for a ray inside the media
// `before` (before the crossing), with POV-Ray's rules for nested and overlapping media
// (the same cases as InteriorStack::cross); `samples` receives the band count to use.
double dispersion_ratio(const InteriorStack& before, uint64_t key, const Interior* in, unsigned& samples);

}  // namespace pov::trace
