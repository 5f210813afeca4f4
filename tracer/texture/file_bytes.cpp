#include "tracer/texture/file_bytes.hpp"

#include <cstdio>
#include <memory>

namespace pov::tex {

bool read_file_bytes(const std::string& path, std::vector<std::uint8_t>& out, std::string& error,
                     std::size_t limit) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) {
        error = "cannot open";
        return false;
    }
    std::uint8_t buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) {
        out.insert(out.end(), buf, buf + n);
        if (out.size() > limit) {
            error = "file too large";
            return false;
        }
    }
    if (std::ferror(f.get())) {
        error = "read error";
        return false;
    }
    return true;
}

}  // namespace pov::tex
