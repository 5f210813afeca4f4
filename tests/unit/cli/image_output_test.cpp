#include <catch2/catch.hpp>

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <fstream>

#include "tracer/cli/image_output.hpp"

using namespace pov;
using namespace pov::cli;

// POV-Ray 3.7 figures (docs/povray-3.7.md §6): rgb 0.5 at ambient 1 with no lights.
TEST_CASE("gamma encoding matches POV-Ray's checks", "[cli]") {
    CHECK(encode_channel(0.5, 1.0, 255) == 188);          // #version 3.7, assumed_gamma 1
    CHECK(encode_channel(0.5, std::nullopt, 255) == 128); // #version 3.6, no assumed_gamma
    CHECK(encode_channel(0.5, 2.2, 255) == 128);          // assumed_gamma 2.2
    CHECK(encode_channel(0.0, 1.0, 255) == 0);
    CHECK(encode_channel(1.0, 1.0, 255) == 255);
    CHECK(encode_channel(7.0, 1.0, 255) == 255);   // clipped
    CHECK(encode_channel(-1.0, 1.0, 255) == 0);
    CHECK(encode_channel(1.0, 1.0, 65535) == 65535);
    // sRGB curve: linear 0.2140 encodes to 0.5 (IEC 61966-2-1)
    CHECK(srgb_encode(0.214041) == Approx(0.5).epsilon(1e-5));
    CHECK(srgb_encode(0.002) == Approx(0.02584));
}

namespace {
trace::Image gradient_image(int w, int h) {
    trace::Image img;
    img.width = w;
    img.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            img.color.emplace_back(double(x) / (w - 1), double(y) / (h - 1), 0.5);
            img.alpha.push_back(1.0);
        }
    return img;
}
}  // namespace

TEST_CASE("write_image writes PNG 8/16, EXR, TGA, PPM, HDR that read back", "[cli]") {
    const auto dir = std::filesystem::temp_directory_path() / "povtrace_image_output_test";
    std::filesystem::create_directories(dir);
    const trace::Image img = gradient_image(8, 4);
    struct Case { const char* name; FileType type; int bits; };
    for (const Case c : {Case{"a.png", FileType::PNG, 8}, Case{"b.png", FileType::PNG, 16},
                         Case{"c.exr", FileType::EXR, 8}, Case{"d.tga", FileType::TGA, 8},
                         Case{"e.ppm", FileType::PPM, 8}, Case{"f.hdr", FileType::HDR, 8}}) {
        const std::string path = (dir / c.name).string();
        write_image(img, 1.0, OutputSpec{path, c.type, c.bits, false});
        auto in = OIIO::ImageInput::open(path);
        REQUIRE(in);
        const auto& spec = in->spec();
        CHECK(spec.width == 8);
        CHECK(spec.height == 4);
        std::vector<float> px(static_cast<size_t>(spec.width * spec.height * spec.nchannels));
        REQUIRE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
        in->close();
        // top-right pixel: red = 1, green = 0, blue = 0.5 working
        const size_t tr = static_cast<size_t>(7 * spec.nchannels);
        CHECK(px[tr + 0] == Approx(1.0).margin(0.01));
        CHECK(px[tr + 1] == Approx(0.0).margin(0.01));
        const bool linear_file = c.type == FileType::EXR || c.type == FileType::HDR;
        CHECK(px[tr + 2] == Approx(linear_file ? 0.5 : srgb_encode(0.5)).margin(0.01));
    }
    // no temporary files are left behind
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("output checks fail early for a missing folder", "[cli]") {
    CHECK_THROWS_WITH(check_output_writable("/nonexistent-povtrace-dir/x.png"), Catch::Contains("does not exist"));
    CHECK_NOTHROW(check_output_writable((std::filesystem::temp_directory_path() / "x.png").string()));
}

TEST_CASE("8-bit files carry exactly encode_channel's codes (table lookup, no pow per pixel)", "[cli]") {
    const auto dir = std::filesystem::temp_directory_path() / "povtrace_image_codes_test";
    std::filesystem::create_directories(dir);
    // values on a fine ramp past 1, plus the two doubles around every code boundary of the
    // formula (found from the formula, not from the writer)
    std::vector<double> values;
    for (int i = -10; i <= 12000; ++i) values.push_back(i * 1e-4);
    for (const std::optional<double> gamma : {std::optional<double>(1.0), std::optional<double>(2.2),
                                              std::optional<double>()}) {
        std::vector<double> v = values;
        for (int k = 1; k < 256; ++k) {
            double lo = 0.0, hi = 1.0;  // encode_channel(lo) < k <= encode_channel(hi)
            for (int it = 0; it < 200; ++it) {
                const double mid = lo + (hi - lo) / 2.0;
                if (mid <= lo || mid >= hi) break;
                (encode_channel(mid, gamma, 255) >= k ? hi : lo) = mid;
            }
            v.push_back(lo);
            v.push_back(hi);
        }
        trace::Image img;
        img.width = int(v.size());
        img.height = 1;
        for (double x : v) {
            img.color.emplace_back(x, x, x);
            img.alpha.push_back(1.0);
        }
        const std::string path = (dir / "codes.png").string();
        write_image(img, gamma, OutputSpec{path, FileType::PNG, 8, false});
        auto in = OIIO::ImageInput::open(path);
        REQUIRE(in);
        std::vector<unsigned char> px(v.size() * 3);
        REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
        in->close();
        size_t mismatches = 0;
        for (size_t i = 0; i < v.size(); ++i)
            if (px[3 * i] != encode_channel(v[i], gamma, 255)) ++mismatches;
        CHECK(mismatches == 0);
    }
    std::filesystem::remove_all(dir);
}

#include <tbb/task_arena.h>

#include <random>

#include "tracer/cli/png_writer.hpp"

TEST_CASE("PNG deflated in pieces reads back exactly (8/16 bit, RGB/RGBA, 1 to 7 pieces)", "[cli][png]") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "povtrace_png_pieces";
    fs::create_directories(dir);
    std::mt19937 rng(3);
    // noise in half of each row and smooth ramps in the other half (long matches across the
    // piece boundaries only when the dictionary is primed), at sizes from one pixel up
    const int sizes[][2] = {{1, 1}, {3, 2}, {640, 480}, {1001, 613}};
    for (int threads : {1, 3, 7}) {
        for (const auto& wh : sizes) {
            for (int bits : {8, 16}) {
                for (int channels : {3, 4}) {
                    const int w = wh[0], h = wh[1];
                    const int max_code = bits == 16 ? 65535 : 255;
                    std::vector<uint16_t> codes(std::size_t(w) * std::size_t(h) * std::size_t(channels));
                    for (std::size_t i = 0; i < codes.size(); ++i) {
                        const std::size_t x = (i / std::size_t(channels)) % std::size_t(w);
                        codes[i] = x < std::size_t(w) / 2 ? uint16_t(rng() % (max_code + 1))
                                                          : uint16_t((i * 37) % std::size_t(max_code + 1));
                    }
                    const fs::path path = dir / ("p" + std::to_string(threads) + "_" + std::to_string(w) + "_" +
                                                 std::to_string(bits) + "_" + std::to_string(channels) + ".png");
                    tbb::task_arena arena(threads);
                    std::vector<unsigned char> bytes;
                    arena.execute([&] { bytes = pov::cli::png_file(w, h, channels, bits, codes.data()); });
                    {
                        std::ofstream f(path, std::ios::binary);
                        f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
                        REQUIRE(f.good());
                    }
                    OIIO::ImageSpec config;  // the stored values, not premultiplied by alpha
                    config.attribute("oiio:UnassociatedAlpha", 1);
                    auto in = OIIO::ImageInput::open(path.string(), &config);
                    REQUIRE(in);
                    const OIIO::ImageSpec& spec = in->spec();
                    REQUIRE(spec.width == w);
                    REQUIRE(spec.height == h);
                    REQUIRE(spec.nchannels == channels);
                    std::vector<uint16_t> back(codes.size());
                    if (bits == 16) {
                        REQUIRE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT16, back.data()));
                    } else {
                        std::vector<unsigned char> b8(codes.size());
                        REQUIRE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, b8.data()));
                        std::copy(b8.begin(), b8.end(), back.begin());
                    }
                    std::size_t wrong = 0;
                    for (std::size_t i = 0; i < codes.size(); ++i) wrong += back[i] != codes[i];
                    INFO(path.string());
                    CHECK(wrong == 0);
                }
            }
        }
    }
    fs::remove_all(dir);
}
