#include "tracer/cli/part_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace pov::cli {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'P', 'V', 'T', 'P', 'A', 'R', 'T', '1'};
constexpr char kEnd[8] = {'P', 'V', 'T', 'E', 'N', 'D', '0', '1'};

template <class T>
void put(std::vector<unsigned char>& out, const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    out.insert(out.end(), p, p + sizeof v);
}

class Reader {
public:
    Reader(const std::vector<unsigned char>& d, const std::string& name) : d_(d), name_(name) {}
    template <class T>
    T get() {
        T v;
        need(sizeof v);
        std::memcpy(&v, d_.data() + pos_, sizeof v);
        pos_ += sizeof v;
        return v;
    }
    void need(size_t n) const {
        if (d_.size() - pos_ < n) throw std::runtime_error("part file '" + name_ + "' is truncated");
    }
    size_t pos_ = 0;

private:
    const std::vector<unsigned char>& d_;
    const std::string& name_;
};

void put_rect(std::vector<unsigned char>& out, const PixelRect& r) {
    for (int v : {r.x0, r.y0, r.x1, r.y1}) put<int32_t>(out, v);
}
PixelRect get_rect(Reader& r) {
    PixelRect p;
    p.x0 = r.get<int32_t>();
    p.y0 = r.get<int32_t>();
    p.x1 = r.get<int32_t>();
    p.y1 = r.get<int32_t>();
    return p;
}

bool inside(const PixelRect& in, const PixelRect& out) {
    return in.empty() || (in.x0 >= out.x0 && in.y0 >= out.y0 && in.x1 <= out.x1 && in.y1 <= out.y1);
}

}  // namespace

std::vector<unsigned char> pack_pixels(const trace::Image& image, const PixelRect& rect) {
    std::vector<unsigned char> out;
    out.reserve(packed_size(rect));
    for (int y = rect.y0; y < rect.y1; ++y)
        for (int x = rect.x0; x < rect.x1; ++x) {
            const size_t i = size_t(y) * size_t(image.width) + size_t(x);
            put(out, image.color[i].r);
            put(out, image.color[i].g);
            put(out, image.color[i].b);
            put(out, image.alpha[i]);
        }
    return out;
}

void unpack_pixels(trace::Image& image, const PixelRect& rect, const unsigned char* data, size_t size) {
    if (size != packed_size(rect) || !inside(rect, {0, 0, image.width, image.height}))
        throw std::runtime_error("internal error: packed pixels do not fit their rectangle");
    double v[4];
    for (int y = rect.y0; y < rect.y1; ++y)
        for (int x = rect.x0; x < rect.x1; ++x) {
            std::memcpy(v, data, sizeof v);
            data += sizeof v;
            const size_t i = size_t(y) * size_t(image.width) + size_t(x);
            image.color[i] = RGB(v[0], v[1], v[2]);
            image.alpha[i] = v[3];
        }
}

void write_part(const std::string& path, const PartHeader& h, const trace::Image& image) {
    std::vector<unsigned char> out(kMagic, kMagic + 8);
    put<int32_t>(out, h.width);
    put<int32_t>(out, h.height);
    put_rect(out, h.area);
    put_rect(out, h.rect);
    put<uint8_t>(out, h.working_gamma ? 1 : 0);
    put<double>(out, h.working_gamma.value_or(0.0));
    put<uint32_t>(out, uint32_t(h.key.size()));
    out.insert(out.end(), h.key.begin(), h.key.end());
    const std::vector<unsigned char> px = pack_pixels(image, h.rect);
    out.insert(out.end(), px.begin(), px.end());
    out.insert(out.end(), kEnd, kEnd + 8);

    const fs::path final_path(path);
    const fs::path dir = final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
    const fs::path tmp = dir / ("." + final_path.filename().string() + ".povtrace-" + std::to_string(::getpid()) + ".tmp");
    {
        std::ofstream f(tmp, std::ios::binary);
        f.write(reinterpret_cast<const char*>(out.data()), std::streamsize(out.size()));
        f.flush();
        if (!f) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw std::runtime_error("cannot write part file '" + path + "'");
        }
    }
    fs::rename(tmp, final_path);
}

Part read_part(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error("cannot open part file '" + path + "'");
    std::vector<unsigned char> d((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    Reader r(d, path);
    r.need(8);
    if (std::memcmp(d.data(), kMagic, 8) != 0) throw std::runtime_error("'" + path + "' is not a povtrace part file");
    r.pos_ = 8;
    Part p;
    PartHeader& h = p.header;
    h.width = r.get<int32_t>();
    h.height = r.get<int32_t>();
    h.area = get_rect(r);
    h.rect = get_rect(r);
    const bool has_gamma = r.get<uint8_t>() != 0;
    const double gamma = r.get<double>();
    if (has_gamma) h.working_gamma = gamma;
    const uint32_t key_len = r.get<uint32_t>();
    r.need(key_len);
    h.key.assign(reinterpret_cast<const char*>(d.data() + r.pos_), key_len);
    r.pos_ += key_len;
    const PixelRect image{0, 0, h.width, h.height};
    if (h.width <= 0 || h.height <= 0 || !inside(h.area, image) || !inside(h.rect, h.area))
        throw std::runtime_error("part file '" + path + "' has an impossible rectangle");
    const size_t n = packed_size(h.rect);
    r.need(n + 8);
    if (d.size() - r.pos_ != n + 8 || std::memcmp(d.data() + r.pos_ + n, kEnd, 8) != 0)
        throw std::runtime_error("part file '" + path + "' is damaged (wrong length or end mark)");
    p.pixels.assign(d.begin() + std::ptrdiff_t(r.pos_), d.begin() + std::ptrdiff_t(r.pos_ + n));
    return p;
}

trace::Image merge_parts(const std::vector<Part>& parts, const std::vector<std::string>& names) {
    if (parts.empty()) throw std::runtime_error("no part files to merge");
    const PartHeader& first = parts.front().header;
    for (size_t i = 1; i < parts.size(); ++i) {
        const PartHeader& h = parts[i].header;
        if (h.width != first.width || h.height != first.height || !(h.area == first.area) ||
            h.working_gamma != first.working_gamma || h.key != first.key)
            throw std::runtime_error("part file '" + names[i] + "' belongs to another render than '" + names[0] +
                                     "' (" + h.key + " / " + first.key + ")");
    }
    trace::Image img;
    img.width = first.width;
    img.height = first.height;
    img.color.assign(size_t(img.width) * size_t(img.height), RGB(0.0));
    img.alpha.assign(img.color.size(), 1.0);
    std::vector<int> owner(img.color.size(), -1);
    long long covered = 0;
    for (size_t i = 0; i < parts.size(); ++i) {
        const PixelRect& r = parts[i].header.rect;
        for (int y = r.y0; y < r.y1; ++y)
            for (int x = r.x0; x < r.x1; ++x) {
                int& o = owner[size_t(y) * size_t(img.width) + size_t(x)];
                if (o >= 0)
                    throw std::runtime_error("part files '" + names[size_t(o)] + "' and '" + names[i] +
                                             "' overlap at column " + std::to_string(x + 1) + ", row " +
                                             std::to_string(y + 1));
                o = int(i);
            }
        covered += r.area();
        unpack_pixels(img, r, parts[i].pixels.data(), parts[i].pixels.size());
    }
    if (covered != first.area.area()) {
        const PixelRect& a = first.area;
        for (int y = a.y0; y < a.y1; ++y)
            for (int x = a.x0; x < a.x1; ++x)
                if (owner[size_t(y) * size_t(img.width) + size_t(x)] < 0)
                    throw std::runtime_error("the part files do not cover the image: column " + std::to_string(x + 1) +
                                             ", row " + std::to_string(y + 1) + " is missing (" +
                                             std::to_string(a.area() - covered) + " pixels in all)");
    }
    return img;
}

std::vector<std::string> find_part_files(const std::string& output) {
    const fs::path out(output);
    const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
    const std::string prefix = out.filename().string() + ".tile";
    std::vector<std::string> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (name.size() > prefix.size() + 5 && name.compare(0, prefix.size(), prefix) == 0 &&
            name.compare(name.size() - 5, 5, ".part") == 0 && name.find("of", prefix.size()) != std::string::npos)
            found.push_back((out.parent_path() / name).string());
    }
    std::sort(found.begin(), found.end());
    return found;
}

}  // namespace pov::cli
