// The direct PNG reader (tracer/texture/png_decode.hpp) against OpenImageIO reading the same
// files: every PNG it takes must come out exactly as through the module (pixels bit for bit,
// palette, indices, the gamma chunks, the header facts the decoding rules read).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "tracer/texture/file_bytes.hpp"
#include "tracer/texture/image.hpp"
#include "tracer/texture/png_decode.hpp"

using namespace pov::tex;
namespace fs = std::filesystem;

namespace {

void same_as_module(const std::string& path) {
    INFO(path);
    std::vector<std::uint8_t> bytes;
    std::string err;
    REQUIRE(read_file_bytes(path, bytes, err));
    const auto direct = decode_png_direct(bytes);
    REQUIRE(direct);
    const auto oiio = load_image_with_module(path, err);
    INFO(err);
    REQUIRE(oiio);
    CHECK(direct->width == oiio->width);
    CHECK(direct->height == oiio->height);
    CHECK(direct->channels == oiio->channels);
    CHECK(direct->has_alpha == oiio->has_alpha);
    CHECK(direct->is_gray == oiio->is_gray);
    CHECK(direct->is_float == oiio->is_float);
    CHECK(direct->bits_per_sample == oiio->bits_per_sample);
    CHECK(direct->premultiplied_in_file == oiio->premultiplied_in_file);
    CHECK(direct->palette_in_file == oiio->palette_in_file);
    CHECK(direct->srgb_in_file == oiio->srgb_in_file);
    CHECK(direct->file_gamma == oiio->file_gamma);
    CHECK(direct->format == oiio->format);
    CHECK(direct->indexed == oiio->indexed);
    CHECK(direct->indices == oiio->indices);
    CHECK(direct->palette == oiio->palette);
    REQUIRE(direct->pixels.size() == oiio->pixels.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < direct->pixels.size(); ++i) differ += direct->pixels[i] != oiio->pixels[i];
    CHECK(differ == 0);
}

}  // namespace

TEST_CASE("direct PNG reading equals OpenImageIO's on the example and POV-Ray images", "[texture][image][png]") {
    const fs::path src(POVTRACE_SOURCE_DIR);
    for (const char* f : {"examples/images/tiles.png", "examples/images/stripes.png", "examples/images/mask.png",
                          "examples/images/palette.png", "examples/images/materials.png",
                          "tests/unit/texture/image_gamma/gama45.png", "tests/unit/texture/image_gamma/srgb.png"})
        same_as_module((src / f).string());
    const fs::path pov("/usr/share/povray-3.7/include");
    for (const char* f : {"povmap.png", "plasma2.png", "bumpmap_.png", "Mount1.png"})
        if (fs::exists(pov / f)) same_as_module((pov / f).string());
}

TEST_CASE("direct PNG reading equals OpenImageIO's at 16 bits and with grey and alpha", "[texture][image][png]") {
    const fs::path dir = fs::temp_directory_path() / ("povtrace_png_decode_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string tiles = (fs::path(POVTRACE_SOURCE_DIR) / "examples/images/tiles.png").string();
    const std::string mask = (fs::path(POVTRACE_SOURCE_DIR) / "examples/images/mask.png").string();
    struct Case { const char* out; std::string args; };
    const Case cases[] = {
        {"rgb16.png", "'" + tiles + "' -d uint16"},
        {"rgba16.png", "'" + mask + "' -d uint16"},
        {"grey8.png", "'" + tiles + "' --ch R -d uint8"},
        {"grey16.png", "'" + tiles + "' --ch R -d uint16"},
        {"greyalpha8.png", "'" + mask + "' --ch R,A -d uint8"},
    };
    for (const Case& c : cases) {
        const std::string cmd = "oiiotool " + c.args + " -o '" + (dir / c.out).string() + "' > /dev/null 2>&1";
        REQUIRE(std::system(cmd.c_str()) == 0);
        same_as_module((dir / c.out).string());
    }
    std::error_code ec;
    fs::remove_all(dir, ec);
}

TEST_CASE("direct PNG reading declines what it does not take", "[texture][image][png]") {
    CHECK_FALSE(decode_png_direct({}));
    CHECK_FALSE(decode_png_direct({'P', '6', '\n'}));
    std::vector<std::uint8_t> bytes;
    std::string err;
    REQUIRE(read_file_bytes(POVTRACE_SOURCE_DIR "/examples/images/tiles.png", bytes, err));
    bytes.resize(bytes.size() / 2);  // truncated: no IEND, so OpenImageIO gets to say what is wrong
    CHECK_FALSE(decode_png_direct(bytes));
}
