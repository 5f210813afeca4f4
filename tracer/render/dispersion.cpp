// Dispersion (docs/photons.md "Dispersion").
#include "tracer/render/dispersion.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace pov::trace {

namespace {

// POV-Ray 3.7's integrated hue curve (its "variant 3", fitted to the colour curve of older
// versions), one entry per 5 nm from 375 to 740 nm, in units of 1e-4 per channel.
constexpr double kTableBase = 375.0, kTableStep = 5.0;
constexpr int kTableSize = 74;
constexpr std::array<std::array<short, 3>, kTableSize> kHueIntegral = {{
    {0, 0, 0},       {9, 0, 38},      {29, 0, 113},    {58, 0, 222},    {94, 0, 363},
    {135, 0, 534},   {178, 0, 734},   {223, 0, 960},   {267, 0, 1210},  {308, 0, 1482},
    {344, 0, 1775},  {374, 0, 2085},  {394, 0, 2412},  {404, 0, 2753},  {404, 0, 3106},
    {404, 0, 3470},  {404, 0, 3841},  {404, 0, 4219},  {404, 0, 4600},  {404, 0, 4984},
    {404, 0, 5368},  {404, 0, 5750},  {404, 0, 6128},  {404, 0, 6500},  {404, 0, 6864},
    {404, 45, 7218}, {404, 131, 7560}, {404, 256, 7888}, {404, 417, 8200}, {404, 612, 8494},
    {404, 839, 8768}, {404, 1095, 9020}, {404, 1378, 9248}, {404, 1684, 9449}, {404, 2013, 9623},
    {404, 2360, 9767}, {404, 2724, 9878}, {404, 3102, 9956}, {404, 3492, 9997}, {404, 3891, 10000},
    {429, 4297, 10000}, {502, 4707, 10000}, {620, 5119, 10000}, {780, 5530, 10000}, {979, 5937, 10000},
    {1215, 6340, 10000}, {1483, 6733, 10000}, {1781, 7117, 10000}, {2105, 7487, 10000}, {2454, 7841, 10000},
    {2823, 8178, 10000}, {3210, 8494, 10000}, {3611, 8786, 10000}, {4024, 9054, 10000}, {4446, 9293, 10000},
    {4873, 9501, 10000}, {5302, 9677, 10000}, {5731, 9817, 10000}, {6155, 9919, 10000}, {6573, 9981, 10000},
    {6982, 10000, 10000}, {7377, 10000, 10000}, {7756, 10000, 10000}, {8116, 10000, 10000}, {8454, 10000, 10000},
    {8767, 10000, 10000}, {9052, 10000, 10000}, {9306, 10000, 10000}, {9525, 10000, 10000}, {9707, 10000, 10000},
    {9849, 10000, 10000}, {9947, 10000, 10000}, {9998, 10000, 10000}, {10000, 10000, 10000},
}};

RGB entry(int i) {
    return RGB(kHueIntegral[size_t(i)][0], kHueIntegral[size_t(i)][1], kHueIntegral[size_t(i)][2]) * 1e-4;
}

double dispersion_of(const Interior* in) { return in == nullptr ? 1.0 : in->dispersion; }
unsigned samples_of(const Interior* in) { return in == nullptr ? 7u : unsigned(in->dispersion_samples); }

}  // namespace

SpectralBand SpectralBand::of(unsigned i, unsigned n) {
    SpectralBand b;
    b.wavelength = float(kSpectralViolet + kSpectralWidth * ((float(i) + 0.5f) / float(n)));
    b.bandwidth = float(kSpectralWidth / float(n));
    return b;
}

double SpectralBand::ior(double eta, double dispersion) const {
    return eta * std::pow(dispersion, -(double(wavelength) - kSpectralCentre) / kSpectralWidth);
}

RGB SpectralBand::hue() const {
    const double w = wavelength, bw = bandwidth;
    return (spectral_hue_integral(w + bw / 2) - spectral_hue_integral(w - bw / 2)) * (kSpectralWidth / bw);
}

RGB spectral_hue_integral(double wavelength) {
    double off = std::clamp((wavelength - kTableBase) / kTableStep, 0.0, double(kTableSize - 1));
    const int i = std::min(int(off), kTableSize - 2);
    off -= i;
    return (1.0 - off) * entry(i) + off * entry(i + 1);
}

double dispersion_ratio(const InteriorStack& before, uint64_t key, const Interior* in, unsigned& samples) {
    samples = samples_of(in);
    const double d = dispersion_of(in);
    const size_t n = before.size();
    if (n == 0) return 1.0 / d;  // entering from the atmosphere (its dispersion is 1)
    if (before[n - 1].key == key) {  // leaving the innermost medium
        if (n == 1) return d;
        const Interior* back = before[n - 2].interior;
        samples = std::max(samples, samples_of(back));
        return d / dispersion_of(back);
    }
    if (before.contains(key)) return 1.0;  // leaving an overlap: no change
    return dispersion_of(before[n - 1].interior) / d;  // entering a nested medium
}

}  // namespace pov::trace
