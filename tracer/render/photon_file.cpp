// Photon map files in POV-Ray 3.7's layout (docs/photons.md, "Photon files").
#include "tracer/render/photon_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

namespace pov::trace {

namespace {
constexpr size_t kPhotonRecord = 20;  // float[3], RGBE[4], kd byte, theta, phi, padding
constexpr int kRgbeOffset = 250;      // POV-Ray's photon exponent offset (photons are mostly dim)

void put_u32(std::string& out, uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(char((v >> (8 * i)) & 0xff));
}
uint32_t get_u32(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
}  // namespace

void photon_rgbe(const float colour[3], unsigned char rgbe[4]) {
    const float v = std::max(colour[0], std::max(colour[1], colour[2]));
    if (!(v >= 1e-32f)) {
        rgbe[0] = rgbe[1] = rgbe[2] = rgbe[3] = 0;
        return;
    }
    int e = 0;
    const float scale = float(std::frexp(v, &e) * 256.0 / v);
    for (int k = 0; k < 3; ++k) rgbe[k] = (unsigned char)(std::max(0.0f, colour[k]) * scale);
    rgbe[3] = (unsigned char)(std::clamp(e + kRgbeOffset, 1, 255));
}

void photon_colour(const unsigned char rgbe[4], float colour[3]) {
    if (rgbe[3] == 0) {
        colour[0] = colour[1] = colour[2] = 0.0f;
        return;
    }
    const float f = float(std::ldexp(1.0, int(rgbe[3]) - (kRgbeOffset + 8)));
    for (int k = 0; k < 3; ++k) colour[k] = float(rgbe[k]) * f;
}

bool save_photon_file(const std::string& path, const std::vector<Photon>& photons, std::string& error) {
    std::string out;
    out.reserve(8 + photons.size() * kPhotonRecord);
    put_u32(out, uint32_t(photons.size()));
    for (const Photon& p : photons) {
        char rec[kPhotonRecord] = {};
        std::memcpy(rec, p.pos, 12);  // IEEE floats, little-endian as on the machines POV-Ray runs on
        photon_rgbe(p.colour, reinterpret_cast<unsigned char*>(rec + 12));
        rec[16] = char(p.axis);
        rec[17] = char(p.theta);
        rec[18] = char(p.phi);
        out.append(rec, kPhotonRecord);
    }
    put_u32(out, 0);  // no media photons
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    if (!f || !f.write(out.data(), std::streamsize(out.size()))) {
        error = "cannot write photon file \"" + path + "\"";
        return false;
    }
    return true;
}

bool load_photon_file(const std::string& path, std::vector<Photon>& photons, size_t& media_count, std::string& error) {
    std::ifstream f(path, std::ios::binary);
    if (!f) {
        error = "cannot open photon file \"" + path + "\"";
        return false;
    }
    const std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    if (data.size() < 4) {
        error = "photon file \"" + path + "\" is too short";
        return false;
    }
    const uint64_t n = get_u32(bytes);
    if (n > (data.size() - 4) / kPhotonRecord) {
        error = "photon file \"" + path + "\" is shorter than its photon count says";
        return false;
    }
    photons.clear();
    photons.reserve(size_t(n));
    for (uint64_t i = 0; i < n; ++i) {
        const unsigned char* rec = bytes + 4 + i * kPhotonRecord;
        Photon p;
        std::memcpy(p.pos, rec, 12);
        photon_colour(rec + 12, p.colour);
        p.axis = rec[16] <= 2 ? rec[16] : 0;  // the split axis of this kd-tree node
        p.theta = static_cast<signed char>(rec[17]);
        p.phi = static_cast<signed char>(rec[18]);
        photons.push_back(p);
    }
    media_count = 0;
    const size_t rest = 4 + size_t(n) * kPhotonRecord;
    if (data.size() >= rest + 4) media_count = get_u32(bytes + rest);  // older files stop after the surface photons
    return true;
}

}  // namespace pov::trace
