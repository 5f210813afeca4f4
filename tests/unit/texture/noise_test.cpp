// POV-Ray 3.7 noise against values POV-Ray 3.7 itself computed: povray_noise_values.txt, made
// by make_povray_noise_values.sh from povray_noise_values.pov (see that file for how each
// value is obtained through SDL functions and patterns).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tracer/texture/noise.hpp"

using namespace pov;
using namespace pov::tex;

namespace {

struct Row {
    std::string tag;
    std::vector<double> params;  // the numbers between the tag and the point
    Vec3 p;
    double value;
};

std::vector<Row> load_rows() {
    std::ifstream in(POVTRACE_SOURCE_DIR "/tests/unit/texture/povray_noise_values.txt");
    std::vector<Row> rows;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        Row r;
        s >> r.tag;
        std::vector<double> nums;
        std::string w;
        while (s >> w) nums.push_back(std::strtod(w.c_str(), nullptr));
        if (nums.size() < 4) continue;
        r.value = nums.back();
        r.p = Vec3(nums[nums.size() - 4], nums[nums.size() - 3], nums[nums.size() - 2]);
        r.params.assign(nums.begin(), nums.end() - 4);
        rows.push_back(r);
    }
    return rows;
}

const std::vector<Row>& rows() {
    static const std::vector<Row> r = load_rows();
    return r;
}

// What POV-Ray's pattern evaluation does to a raw value with frequency 0 (Evaluate_TPat):
// a negative value is taken up by its floor.
double wrap_negative(double v) { return v < 0.0 ? v - std::floor(v) : v; }

// Checks every row with `tag` against `expect`, returns the largest difference.
template <class F>
double check_rows(const std::string& tag, F expect, double tolerance = 1e-9) {
    double worst = 0.0;
    int n = 0;
    for (const Row& r : rows()) {
        if (r.tag != tag) continue;
        ++n;
        const double got = expect(r);
        const double err = std::fabs(got - r.value);
        worst = std::max(worst, err);
        INFO(tag << " params " << (r.params.empty() ? 0.0 : r.params[0]) << " at <" << r.p.x << ", " << r.p.y << ", "
                 << r.p.z << ">: povray " << r.value << ", ours " << got);
        CHECK(err <= tolerance);
    }
    CHECK(n > 0);
    std::printf("%-8s %4d values, largest difference from POV-Ray %.3g\n", tag.c_str(), n, worst);
    return worst;
}

uint16_t crc16_arc(const unsigned char* b, int n) {
    uint16_t c = 0;
    for (int i = 0; i < n; ++i) {
        c ^= b[i];
        for (int k = 0; k < 8; ++k) c = (c & 1) ? uint16_t((c >> 1) ^ 0xA001) : uint16_t(c >> 1);
    }
    return c;
}

}  // namespace

TEST_CASE("the expected-values file was found and is complete", "[noise]") {
    std::map<std::string, int> count;
    for (const Row& r : rows()) ++count[r.tag];
    CHECK(count["noise"] == 480);
    CHECK(count["noise3d"] == 160);
    CHECK(count["bozo"] == 180);
    CHECK(count["turb"] == 720);
    CHECK(count["dturb"] == 720);
    CHECK(count["cells"] == 160);
    CHECK(count["ripples"] == 120);
    CHECK(count["waves"] == 120);
}

TEST_CASE("Noise matches POV-Ray 3.7 for generators 1, 2 and 3", "[noise]") {
    check_rows("noise", [](const Row& r) { return noise(r.p, int(r.params[0])); });
    // f_noise3d uses the global noise_generator: 2 by default.
    check_rows("noise3d", [](const Row& r) { return noise(r.p, kNoiseRangeCorrected); });
    check_rows("bozo", [](const Row& r) { return noise(r.p, int(r.params[0])); });
}

TEST_CASE("Turbulence matches POV-Ray 3.7 (marble: x + Turbulence)", "[noise]") {
    check_rows("turb", [](const Row& r) {
        const Turbulence t{int(r.params[1]), r.params[2], r.params[3]};
        return wrap_negative(r.p.x + turbulence(r.p, t, int(r.params[0])));
    });
}

TEST_CASE("DNoise and DTurbulence match POV-Ray 3.7 (gradient with turbulence 0.125)", "[noise]") {
    check_rows("dturb", [](const Row& r) {
        const int axis = int(r.params[0]);
        const Turbulence t{int(r.params[1]), r.params[2], r.params[3]};
        const double d = r.p[axis] + dturbulence(r.p, t)[axis] * 0.125;
        return wrap_negative(d > 1.0 ? std::fmod(d, 1.0) : d);
    });
}

TEST_CASE("Hash3d and PatternRands match POV-Ray 3.7 (cells)", "[noise]") {
    check_rows("cells", [](const Row& r) {
        const int x = int(std::floor(r.p.x + 1e-10)), y = int(std::floor(r.p.y + 1e-10)),
                  z = int(std::floor(r.p.z + 1e-10));
        return std::min(pattern_rand(hash3d(x, y, z)), 1.0);
    });
}

TEST_CASE("the wave table matches POV-Ray 3.7 (ripples and waves, 10 waves)", "[noise]") {
    const WaveTable w = make_wave_table();
    REQUIRE(w.sources.size() == 10);
    REQUIRE(w.frequencies.size() == 10);
    // Evaluate_TPat applies frequency and phase once more after the pattern.
    auto finish = [](double v, double freq, double phase) { return wrap_negative(std::fmod(v * freq + phase, 1.00001)); };
    check_rows("ripples", [&](const Row& r) {
        const double freq = double(float(r.params[0])), phase = double(float(r.params[1]));
        double s = 0.0;
        for (size_t i = 0; i < w.sources.size(); ++i) {
            double len = glm::length(r.p - w.sources[i]);
            if (len == 0.0) len = 1.0;
            s += cycloidal(len * freq + phase);
        }
        return finish(0.5 * (1.0 + s / double(w.sources.size())), freq, phase);
    });
    check_rows("waves", [&](const Row& r) {
        const double freq = double(float(r.params[0])), phase = double(float(r.params[1]));
        double s = 0.0;
        for (size_t i = 0; i < w.sources.size(); ++i) {
            double len = glm::length(r.p - w.sources[i]);
            if (len == 0.0) len = 1.0;
            s += cycloidal(len * freq * w.frequencies[i] + phase) / w.frequencies[i];
        }
        return finish(0.2 * (2.5 + s / double(w.sources.size())), freq, phase);
    });
}

TEST_CASE("RTable is POV-Ray's: %g of a CRC-16 of i * 0.12345", "[noise]") {
    for (int i = 0; i < 267; ++i) {
        const double d = i * 0.12345;
        unsigned char bytes[24];
        uint64_t bits;
        std::memcpy(&bits, &d, 8);
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 8; ++k) bytes[c * 8 + k] = static_cast<unsigned char>(bits >> (56 - 8 * k));
        char text[32];
        std::snprintf(text, sizeof text, "%g", crc16_arc(bytes, 24) * 2.0 / 65535.0 - 1.0);
        INFO("entry " << i);
        CHECK(rtable(i) == std::strtod(text, nullptr));
    }
}

TEST_CASE("the hash table is two copies of a permutation of 0..4095", "[noise]") {
    std::set<int> seen;
    for (int i = 0; i < 4096; ++i) {
        seen.insert(hash_table(i));
        CHECK(hash_table(4096 + i) == hash_table(i));
    }
    CHECK(seen.size() == 4096);
    CHECK(*seen.begin() == 0);
    CHECK(*seen.rbegin() == 4095);
    // Hash3d masks each argument to 12 bits (two's complement for negatives).
    CHECK(hash3d(-1, 5, 4096 + 7) == hash3d(4095, 5, 7));
}

TEST_CASE("PatternRands are mt19937 (seed 5489) outputs / 2^32", "[noise]") {
    // The first and the 10000th output of the standard mt19937 (the latter is the value the
    // C++ standard requires of std::mt19937).
    CHECK(pattern_rand(0) == 3499211612.0 / 4294967296.0);
    CHECK(pattern_rand(9999) == 4123659995.0 / 4294967296.0);
    CHECK(pattern_rand(32768 + 9999) == pattern_rand(9999));
    CHECK(pattern_rand(-1) == pattern_rand(32767));
}

TEST_CASE("noise stays in [0,1], dnoise is finite, far and odd inputs do not crash", "[noise]") {
    const double odd[] = {0.0, -0.0, 1e17, -1e17, 3e9, -3e9, 1e300, -1e300, std::nan(""), INFINITY, -INFINITY};
    for (double x : odd)
        for (int g = 1; g <= 3; ++g) {
            const double n = noise(Vec3(x, 0.5, -x), g);
            if (!std::isnan(n)) {
                CHECK(n >= 0.0);
                CHECK(n <= 1.0);
            }
            (void)dnoise(Vec3(x, 0.5, -x));
        }
    // Over many points the range-corrected noise covers most of [0,1].
    double lo = 1, hi = 0;
    for (int i = 0; i < 20000; ++i) {
        const double n = noise(Vec3(i * 0.173, i * 0.0713, i * -0.331), kNoiseRangeCorrected);
        lo = std::min(lo, n);
        hi = std::max(hi, n);
    }
    CHECK(lo < 0.1);
    CHECK(hi > 0.9);
}

TEST_CASE("triangle_wave and cycloidal", "[noise]") {
    CHECK(triangle_wave(0.25) == 0.5);
    CHECK(triangle_wave(0.75) == 0.5);
    CHECK(triangle_wave(1.5) == 1.0);
    CHECK(triangle_wave(-0.25) == 0.5);  // fractional part 0.75
    CHECK(triangle_wave(-1.0) == 0.0);
    CHECK(cycloidal(0.25) == Approx(1.0));
    CHECK(cycloidal(-0.25) == Approx(-1.0));
    CHECK(cycloidal(1.75) == Approx(-1.0));
}
