// Image file reading (through the OpenImageIO module) and POV-Ray 3.7's image gamma rules.
// Input images are made here: a PPM with known bytes, converted by oiiotool (OpenImageIO's
// command-line tool, a declared dependency) to the other formats, and PNG files written
// byte by byte (indexed, with sRGB/gAMA chunks) that oiiotool cannot make.
#include <catch2/catch.hpp>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tracer/texture/gif_palette.hpp"
#include "tracer/texture/image.hpp"
#include "tracer/texture/png_palette.hpp"

using namespace pov::tex;
namespace fs = std::filesystem;

namespace {

// 4x3 pixels, top row first.
const unsigned char kRgb[12][3] = {{255, 0, 0},   {0, 255, 0},     {0, 0, 255},     {128, 64, 32},
                                   {10, 20, 30},  {200, 100, 50},  {1, 2, 3},       {250, 251, 252},
                                   {0, 0, 0},     {255, 255, 255}, {128, 128, 128}, {77, 88, 99}};
const unsigned char kAlpha[12] = {255, 0, 128, 64, 255, 255, 10, 200, 0, 1, 254, 100};

// One folder per process (ctest runs test cases in parallel processes), removed at exit.
struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::path(POVTRACE_BINARY_DIR) / "tests" / ("texture_images_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

fs::path dir() {
    static const TempDir d;
    return d.path;
}

void write_bytes(const fs::path& p, const std::vector<unsigned char>& b) {
    std::ofstream f(p, std::ios::binary);
    f.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

std::vector<unsigned char> read_bytes(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::vector<unsigned char>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// The source images: rgb.ppm and a.pgm (the alpha values), once.
void make_sources() {
    static bool done = false;
    if (done) return;
    std::vector<unsigned char> ppm = {'P', '6', '\n', '4', ' ', '3', '\n', '2', '5', '5', '\n'};
    for (auto& p : kRgb) ppm.insert(ppm.end(), p, p + 3);
    write_bytes(dir() / "rgb.ppm", ppm);
    std::vector<unsigned char> pgm = {'P', '5', '\n', '4', ' ', '3', '\n', '2', '5', '5', '\n'};
    pgm.insert(pgm.end(), kAlpha, kAlpha + 12);
    write_bytes(dir() / "a.pgm", pgm);
    done = true;
}

// Runs oiiotool with `args` in the image folder; the result must exist.
fs::path oiiotool(const std::string& args, const std::string& out) {
    make_sources();
    const std::string cmd = "cd '" + dir().string() + "' && oiiotool " + args + " -o " + out + " > /dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    REQUIRE(fs::exists(dir() / out));
    return dir() / out;
}

void put32(std::vector<unsigned char>& v, uint32_t x) {
    for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<unsigned char>(x >> s));
}

void chunk(std::vector<unsigned char>& png, const char* type, const std::vector<unsigned char>& data) {
    put32(png, uint32_t(data.size()));
    const size_t start = png.size();
    png.insert(png.end(), type, type + 4);
    png.insert(png.end(), data.begin(), data.end());
    put32(png, uint32_t(crc32(0, &png[start], uInt(png.size() - start))));
}

// A PNG from unfiltered rows (each row gets filter byte `filter`, applied here for 0 and 1).
std::vector<unsigned char> make_png(int w, int h, int depth, int colour_type, const std::vector<std::vector<unsigned char>>& rows,
                                    const std::vector<std::pair<std::string, std::vector<unsigned char>>>& extra,
                                    int filter = 0) {
    std::vector<unsigned char> png = {137, 80, 78, 71, 13, 10, 26, 10};
    std::vector<unsigned char> ihdr;
    put32(ihdr, uint32_t(w));
    put32(ihdr, uint32_t(h));
    ihdr.insert(ihdr.end(), {static_cast<unsigned char>(depth), static_cast<unsigned char>(colour_type), 0, 0, 0});
    chunk(png, "IHDR", ihdr);
    for (auto& [type, data] : extra) chunk(png, type.c_str(), data);
    std::vector<unsigned char> raw;
    for (const auto& r : rows) {
        raw.push_back(static_cast<unsigned char>(filter));
        for (size_t i = 0; i < r.size(); ++i)
            raw.push_back(filter == 1 && i > 0 ? static_cast<unsigned char>(r[i] - r[i - 1]) : r[i]);
    }
    uLongf len = compressBound(uLong(raw.size()));
    std::vector<unsigned char> z(len);
    REQUIRE(compress(z.data(), &len, raw.data(), uLong(raw.size())) == Z_OK);
    z.resize(len);
    chunk(png, "IDAT", z);
    chunk(png, "IEND", {});
    return png;
}

ImageData load_ok(const fs::path& p) {
    std::string err;
    auto img = load_image(p.string(), err);
    INFO(p.string() << ": " << err);
    REQUIRE(img);
    CHECK(err.empty());
    return *img;
}

void check_rgb(const ImageData& img, double tol) {
    REQUIRE(img.width == 4);
    REQUIRE(img.height == 3);
    REQUIRE(img.pixels.size() == 48);
    for (int i = 0; i < 12; ++i)
        for (int c = 0; c < 3; ++c) {
            INFO(img.format << " pixel " << i << " channel " << c);
            CHECK(std::fabs(img.at(i % 4, i / 4)[c] - kRgb[i][c] / 255.0) <= tol);
        }
}

}  // namespace

TEST_CASE("8-bit formats written by oiiotool read back exactly", "[image]") {
    for (const char* ext : {"png", "tga", "tif", "bmp", "ppm"}) {
        const ImageData img = load_ok(oiiotool("rgb.ppm", std::string("rgb.") + ext));
        check_rgb(img, 1e-7);
        CHECK_FALSE(img.has_alpha);
        CHECK(img.at(0, 0)[3] == 1.0f);
        CHECK_FALSE(img.is_float);
    }
}

TEST_CASE("grey, 16-bit, float and lossy formats", "[image]") {
    const ImageData g = load_ok(oiiotool("a.pgm", "a.pgm.png"));
    CHECK(g.is_gray);
    for (int i = 0; i < 12; ++i) {
        CHECK(g.at(i % 4, i / 4)[0] == Approx(kAlpha[i] / 255.0).margin(1e-7));
        CHECK(g.at(i % 4, i / 4)[2] == g.at(i % 4, i / 4)[0]);
    }
    const ImageData p16 = load_ok(oiiotool("rgb.ppm -d uint16", "rgb16.png"));
    CHECK(p16.bits_per_sample == 16);
    check_rgb(p16, 1e-7);
    const ImageData exr = load_ok(oiiotool("rgb.ppm -d half", "rgb.exr"));
    CHECK(exr.is_float);
    check_rgb(exr, 5e-4);  // half precision
    const ImageData hdr = load_ok(oiiotool("rgb.ppm", "rgb.hdr"));
    CHECK(hdr.is_float);
    for (int i = 0; i < 12; ++i)  // RGBE: 8 bits of mantissa shared by the three channels
        for (int c = 0; c < 3; ++c) CHECK(hdr.at(i % 4, i / 4)[c] == Approx(kRgb[i][c] / 255.0).margin(4e-3));
    // Lossy even at quality 100 without chroma subsampling: a few codes off.
    check_rgb(load_ok(oiiotool("rgb.ppm --attrib jpeg:subsampling 4:4:4 --compression jpeg:100", "rgb.jpg")), 0.04);
    // GIF: a palette; these 12 colours fit in it exactly.
    const ImageData gif = load_ok(oiiotool("rgb.ppm", "rgb.gif"));
    CHECK(gif.palette_in_file);
    check_rgb(gif, 1e-7);
    // The indices, read from the file, point at the same colours.
    REQUIRE(gif.indexed);
    for (int i = 0; i < 12; ++i)
        for (int c = 0; c < 3; ++c) CHECK(gif.palette[gif.indices[size_t(i)]][size_t(c)] == Approx(kRgb[i][c] / 255.0));
    // oiiotool marks index 0 transparent (unused by these pixels): the pixels stay opaque.
    for (int i = 0; i < 12; ++i) CHECK(gif.at(i % 4, i / 4)[3] == 1.0f);
}

TEST_CASE("alpha is read as stored, not premultiplied", "[image]") {
    // oiiotool's pixels are premultiplied unless marked otherwise: marked unassociated, they
    // go into PNG, TGA and TIFF unchanged; EXR stores them premultiplied as they are.
    const std::string rgba = "rgb.ppm a.pgm --chappend --chnames R,G,B,A";
    struct Case {
        const char* file;
        std::string args;
        bool premultiplied;
    };
    for (const Case& k : {Case{"rgba.png", rgba + " --attrib oiio:UnassociatedAlpha 1", false},
                          Case{"rgba.tga", rgba + " --attrib oiio:UnassociatedAlpha 1", false},
                          Case{"rgba_u.tif", rgba + " --attrib oiio:UnassociatedAlpha 1", false},
                          Case{"rgba_a.tif", rgba, true}, Case{"rgba.exr", rgba, true}}) {
        const ImageData img = load_ok(oiiotool(k.args, k.file));
        INFO(k.file);
        REQUIRE(img.has_alpha);
        CHECK(img.premultiplied_in_file == k.premultiplied);
        const double tol = img.is_float ? 5e-4 : 1e-7;
        for (int i = 0; i < 12; ++i) {
            CHECK(img.at(i % 4, i / 4)[3] == Approx(kAlpha[i] / 255.0).margin(tol));
            for (int c = 0; c < 3; ++c) CHECK(img.at(i % 4, i / 4)[c] == Approx(kRgb[i][c] / 255.0).margin(tol));
        }
    }
}

TEST_CASE("indexed PNG: colours from OpenImageIO, indices and palette from the file", "[image]") {
    // 5x2 pixels, 2-bit indices; palette of 4 entries with tRNS alpha for the first two.
    const std::vector<unsigned char> plte = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30};
    const std::vector<unsigned char> trns = {0, 128};
    const int idx[2][5] = {{0, 1, 2, 3, 1}, {3, 3, 2, 0, 2}};
    for (int filter : {0, 1}) {
        std::vector<std::vector<unsigned char>> rows;
        for (auto& r : idx) {
            std::vector<unsigned char> packed(2, 0);
            for (int x = 0; x < 5; ++x) packed[size_t(x / 4)] |= static_cast<unsigned char>(r[x] << (6 - 2 * (x % 4)));
            rows.push_back(packed);
        }
        const fs::path p = dir() / ("indexed" + std::to_string(filter) + ".png");
        write_bytes(p, make_png(5, 2, 2, 3, rows, {{"PLTE", plte}, {"tRNS", trns}}, filter));
        const ImageData img = load_ok(p);
        REQUIRE(img.indexed);
        CHECK(img.palette_in_file);
        REQUIRE(img.palette.size() == 4);
        CHECK(img.palette[1][1] == 1.0f);
        CHECK(img.palette[1][3] == Approx(128 / 255.0));
        CHECK(img.palette[0][3] == 0.0f);
        CHECK(img.palette[3][3] == 1.0f);
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 5; ++x) {
                const int k = idx[y][x];
                CHECK(img.indices[size_t(y * 5 + x)] == k);
                for (int c = 0; c < 3; ++c) CHECK(img.at(x, y)[c] == Approx(plte[size_t(3 * k + c)] / 255.0));
                CHECK(img.at(x, y)[3] == Approx(img.palette[size_t(k)][3]));
            }
    }
}

namespace {
// A GIF with a global 4-colour table, written byte by byte: LZW codes of 3 bits (a clear code
// before every two literals keeps the width), optionally interlaced and with a transparent
// index. `rows` are in display order.
std::vector<unsigned char> make_gif(int w, int h, const std::vector<int>& idx, bool interlaced, int transparent) {
    std::vector<unsigned char> g = {'G', 'I', 'F', '8', '9', 'a'};
    auto le16 = [&](int v) {
        g.push_back(static_cast<unsigned char>(v & 255));
        g.push_back(static_cast<unsigned char>(v >> 8));
    };
    le16(w);
    le16(h);
    g.insert(g.end(), {0x81, 0, 0});
    g.insert(g.end(), {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30});
    if (transparent >= 0) g.insert(g.end(), {0x21, 0xF9, 4, 1, 0, 0, static_cast<unsigned char>(transparent), 0});
    g.push_back(0x2C);
    le16(0);
    le16(0);
    le16(w);
    le16(h);
    g.push_back(interlaced ? 0x40 : 0);
    g.push_back(2);  // minimum code size
    std::vector<int> order;  // file row order
    if (interlaced) {
        for (int y = 0; y < h; y += 8) order.push_back(y);
        for (int y = 4; y < h; y += 8) order.push_back(y);
        for (int y = 2; y < h; y += 4) order.push_back(y);
        for (int y = 1; y < h; y += 2) order.push_back(y);
    } else {
        for (int y = 0; y < h; ++y) order.push_back(y);
    }
    std::vector<int> codes;
    int n = 0;
    for (int y : order)
        for (int x = 0; x < w; ++x) {
            if (n++ % 2 == 0) codes.push_back(4);  // clear
            codes.push_back(idx[size_t(y * w + x)]);
        }
    codes.push_back(5);  // end
    std::vector<unsigned char> data;
    size_t bit = 0;
    for (int c : codes)
        for (int i = 0; i < 3; ++i, ++bit) {
            if (bit % 8 == 0) data.push_back(0);
            data.back() |= static_cast<unsigned char>(((c >> i) & 1) << (bit % 8));
        }
    for (size_t i = 0; i < data.size(); i += 255) {
        const size_t len = std::min<size_t>(255, data.size() - i);
        g.push_back(static_cast<unsigned char>(len));
        g.insert(g.end(), data.begin() + long(i), data.begin() + long(i + len));
    }
    g.push_back(0);
    g.push_back(0x3B);
    return g;
}
}  // namespace

TEST_CASE("GIF palette indices, plain and interlaced, with a transparent index", "[image]") {
    const int w = 3, h = 10;
    std::vector<int> idx(size_t(w * h));
    for (int i = 0; i < w * h; ++i) idx[size_t(i)] = (i * 7 + i / 3) % 4;
    const float colours[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {10 / 255.0f, 20 / 255.0f, 30 / 255.0f}};
    for (bool interlaced : {false, true}) {
        const fs::path p = dir() / (interlaced ? "interlaced.gif" : "plain.gif");
        write_bytes(p, make_gif(w, h, idx, interlaced, 2));
        const ImageData img = load_ok(p);
        INFO(p.string());
        REQUIRE(img.indexed);
        CHECK(img.has_alpha);
        REQUIRE(img.palette.size() == 4);
        CHECK(img.palette[2][3] == 0.0f);
        CHECK(img.palette[1][3] == 1.0f);
        for (int i = 0; i < w * h; ++i) {
            CHECK(img.indices[size_t(i)] == idx[size_t(i)]);
            // Pixels as POV-Ray sees them: the palette's colour, alpha 0 for the transparent index.
            CHECK(img.at(i % w, i / w)[3] == (idx[size_t(i)] == 2 ? 0.0f : 1.0f));
            for (int c = 0; c < 3; ++c) {
                CHECK(img.palette[size_t(idx[size_t(i)])][size_t(c)] == Approx(colours[idx[size_t(i)]][c]));
                CHECK(img.at(i % w, i / w)[c] == Approx(colours[idx[size_t(i)]][c]));
            }
        }
    }
    // Truncated GIFs: no crash, an error or a partial image of the right size.
    const auto bytes = read_bytes(dir() / "plain.gif");
    for (size_t len = 1; len < bytes.size(); len += 3) {
        write_bytes(dir() / "cut.gif", std::vector<unsigned char>(bytes.begin(), bytes.begin() + long(len)));
        std::string err;
        auto img = load_image((dir() / "cut.gif").string(), err);
        CHECK((!img || (img->width == w && img->height == h)));
        CHECK((img || !err.empty()));
    }
}

TEST_CASE("PNG sRGB and gAMA chunks are seen", "[image]") {
    const std::vector<std::vector<unsigned char>> rows = {{128, 128, 128}};
    write_bytes(dir() / "srgb.png", make_png(1, 1, 8, 2, rows, {{"sRGB", {0}}}));
    write_bytes(dir() / "gama.png", make_png(1, 1, 8, 2, rows, {{"gAMA", {0, 0, 0xB1, 0x8F}}}));  // 45455
    write_bytes(dir() / "plain.png", make_png(1, 1, 8, 2, rows, {}));
    const ImageData s = load_ok(dir() / "srgb.png"), g = load_ok(dir() / "gama.png"), n = load_ok(dir() / "plain.png");
    CHECK(s.srgb_in_file);
    CHECK(g.file_gamma == Approx(2.2).epsilon(1e-4));
    CHECK_FALSE(n.srgb_in_file);
    CHECK(n.file_gamma == 0.0);
    CHECK(n.at(0, 0)[0] == Approx(128 / 255.0));

    // POV-Ray 3.7 defaults (assumed_gamma 1): all three decode as sRGB except the gAMA file.
    ImageGammaOptions o;
    o.type = ImageFileType::Png;
    ImageData sd = s, gd = g, nd = n;
    decode_image(sd, resolve_image_decoding(s, o));
    decode_image(gd, resolve_image_decoding(g, o));
    decode_image(nd, resolve_image_decoding(n, o));
    const double srgb128 = std::pow((128 / 255.0 + 0.055) / 1.055, 2.4);
    CHECK(sd.at(0, 0)[0] == Approx(srgb128).epsilon(1e-6));
    CHECK(nd.at(0, 0)[0] == Approx(srgb128).epsilon(1e-6));
    CHECK(gd.at(0, 0)[0] == Approx(std::pow(128 / 255.0, 1 / 0.45455)).epsilon(1e-5));
    // A user gamma wins over the chunks.
    o.user_gamma = GammaCurve::power(1.0);
    const ImageDecoding d = resolve_image_decoding(s, o);
    CHECK_FALSE(d.apply);
}

TEST_CASE("POV-Ray 3.7 image gamma rules per format and scene mode", "[image]") {
    ImageData any;
    any.has_alpha = true;
    auto kind = [&](ImageFileType t, ImageGammaOptions o) {
        o.type = t;
        const ImageDecoding d = resolve_image_decoding(any, o);
        if (!d.apply) return std::string("none");
        std::string s = d.file_curve.kind == GammaCurve::Kind::Srgb      ? "srgb"
                        : d.file_curve.kind == GammaCurve::Kind::Neutral ? "linear"
                                                                         : "pow" + std::to_string(d.file_curve.gamma).substr(0, 3);
        if (d.working_curve) s += "->work" + std::to_string(d.working_curve->gamma).substr(0, 3);
        return s;
    };
    ImageGammaOptions v37;  // #version 3.7, assumed_gamma 1 (or none)
    for (auto t : {ImageFileType::Png, ImageFileType::Jpeg, ImageFileType::Gif, ImageFileType::Tga, ImageFileType::Bmp})
        CHECK(kind(t, v37) == "srgb");
    for (auto t : {ImageFileType::Ppm, ImageFileType::Pgm, ImageFileType::Tiff, ImageFileType::Exr, ImageFileType::Hdr,
                   ImageFileType::Iff})
        CHECK(kind(t, v37) == "none");
    // assumed_gamma 2.2 in a 3.7 scene: sRGB files are re-encoded to the working gamma, linear
    // ones (EXR, HDR) too.
    ImageGammaOptions w22;
    w22.working_gamma = 2.2;
    CHECK(kind(ImageFileType::Png, w22) == "srgb->work2.2");
    CHECK(kind(ImageFileType::Exr, w22) == "linear->work2.2");
    CHECK(kind(ImageFileType::Ppm, w22) == "none");
    // assumed_gamma 2.2 in a #version 3.6 scene: files without gamma information are taken as
    // encoded with the working gamma (nothing to do), PNG without chunks too.
    ImageGammaOptions v36 = w22;
    v36.legacy_assumed_gamma = true;
    CHECK(kind(ImageFileType::Png, v36) == "none");
    CHECK(kind(ImageFileType::Tga, v36) == "none");
    CHECK(kind(ImageFileType::Ppm, v36) == "none");
    CHECK(kind(ImageFileType::Exr, v36) == "linear->work2.2");
    // Pre-3.7 scene without assumed_gamma: no gamma handling, unless the image says gamma.
    ImageGammaOptions old;
    old.working_gamma = std::nullopt;
    CHECK(kind(ImageFileType::Png, old) == "none");
    old.user_gamma = GammaCurve::power(2.2);
    CHECK(kind(ImageFileType::Png, old) == "pow2.2");
    // bump_map / image_pattern: none unless gamma is given, and then no working gamma.
    ImageGammaOptions bump = w22;
    bump.colour_context = false;
    CHECK(kind(ImageFileType::Png, bump) == "none");
    bump.user_gamma = GammaCurve::srgb();
    CHECK(kind(ImageFileType::Png, bump) == "srgb");
    // `gamma` on a PPM or TIFF is used as given.
    ImageGammaOptions user = v37;
    user.user_gamma = GammaCurve::power(1.8);
    CHECK(kind(ImageFileType::Ppm, user) == "pow1.8");
    CHECK(kind(ImageFileType::Tiff, user) == "pow1.8");
    CHECK(kind(ImageFileType::Hdr, user) == "pow1.8");

    // Premultiplied: EXR yes, PNG/TGA no, TIFF as the file says; the keyword overrides.
    any.premultiplied_in_file = false;
    ImageGammaOptions p = v37;
    p.type = ImageFileType::Exr;
    CHECK(resolve_image_decoding(any, p).premultiplied);
    p.type = ImageFileType::Png;
    CHECK_FALSE(resolve_image_decoding(any, p).premultiplied);
    p.user_premultiplied = true;
    CHECK(resolve_image_decoding(any, p).premultiplied);
    p.type = ImageFileType::Tiff;
    p.user_premultiplied.reset();
    any.premultiplied_in_file = true;
    CHECK(resolve_image_decoding(any, p).premultiplied);
}

TEST_CASE("decode_image un-premultiplies and leaves alpha alone", "[image]") {
    ImageData img;
    img.width = 2;
    img.height = 1;
    img.has_alpha = true;
    img.bits_per_sample = 8;
    img.pixels = {0.25f, 0.5f, 0.1f, 0.5f, 0.3f, 0.3f, 0.3f, 0.0f};
    ImageDecoding d;
    d.premultiplied = true;
    decode_image(img, d);
    CHECK(img.pixels[0] == Approx(0.5));
    CHECK(img.pixels[1] == Approx(1.0));
    CHECK(img.pixels[3] == 0.5f);
    CHECK(img.pixels[4] == Approx(0.3));  // alpha 0: left as it is
}

TEST_CASE("image types from extensions", "[image]") {
    CHECK(image_type_from_extension("a/b.PNG") == ImageFileType::Png);
    CHECK(image_type_from_extension("x.jpeg") == ImageFileType::Jpeg);
    CHECK(image_type_from_extension("x.Tif") == ImageFileType::Tiff);
    CHECK(image_type_from_extension("x.hdr") == ImageFileType::Hdr);
    CHECK_FALSE(image_type_from_extension("x.webp"));
    CHECK_FALSE(image_type_from_extension("noext"));
}

TEST_CASE("missing, empty, garbage and truncated files give an error, never a crash", "[image]") {
    std::string err;
    CHECK_FALSE(load_image((dir() / "does-not-exist.png").string(), err));
    CHECK_FALSE(err.empty());
    err.clear();
    CHECK_FALSE(load_image(dir().string(), err));  // a directory
    CHECK_FALSE(err.empty());

    write_bytes(dir() / "empty.png", {});
    std::vector<unsigned char> garbage(3000);
    uint32_t s = 12345;
    for (auto& b : garbage) b = static_cast<unsigned char>((s = s * 1103515245u + 12345u) >> 24);
    for (const char* name : {"empty.png", "garbage.png", "garbage.jpg", "garbage.tga", "garbage.exr", "garbage.gif"}) {
        if (std::string(name) != "empty.png") write_bytes(dir() / name, garbage);
        err.clear();
        INFO(name);
        CHECK_FALSE(load_image((dir() / name).string(), err));
        CHECK_FALSE(err.empty());
        CHECK(err.find('\n') == std::string::npos);  // one line, for file:line:column messages
    }

    // Truncated copies of real files. PNG and TGA must fail; a truncated JPEG is decoded by
    // libjpeg with its missing part filled in (OpenImageIO reports a warning only), so it may
    // load, but must then have the full size.
    const fs::path big_png = oiiotool("--pattern checker:width=4:height=4 64x64 3 -d uint8", "big.png");
    const fs::path big_jpg = oiiotool("--pattern checker:width=4:height=4 64x64 3 -d uint8", "big.jpg");
    const fs::path big_tga = oiiotool("--pattern checker:width=4:height=4 64x64 4 -d uint8", "big.tga");
    const fs::path pal_png = dir() / "indexed0.png";
    for (const fs::path& src : {big_png, big_jpg, big_tga}) {
        const auto bytes = read_bytes(src);
        REQUIRE(bytes.size() > 40);
        for (size_t len : {size_t(1), size_t(8), size_t(20), bytes.size() / 3, bytes.size() / 2, bytes.size() - 20,
                           bytes.size() - 1}) {
            const fs::path cut = dir() / ("cut_" + std::to_string(len) + "_" + src.filename().string());
            write_bytes(cut, std::vector<unsigned char>(bytes.begin(), bytes.begin() + long(len)));
            err.clear();
            auto img = load_image(cut.string(), err);
            INFO(cut.string() << ": " << err);
            if (src == big_jpg && img) {
                CHECK(img->width == 64);
                CHECK(img->height == 64);
            } else if (len < bytes.size() / 2 || (src.extension() == ".png" && len < bytes.size() - 12)) {
                CHECK_FALSE(img);
                CHECK_FALSE(err.empty());
            }
            // A PNG cut in its closing IEND chunk, or a TGA cut in its footer, may still hold
            // every pixel.
        }
    }
    // Corrupted (not truncated) image data in an indexed PNG: bytes flipped in the IDAT.
    if (fs::exists(pal_png)) {
        auto bytes = read_bytes(pal_png);
        for (size_t i = bytes.size() - 30; i < bytes.size() - 14; ++i) bytes[i] ^= 0x5a;
        write_bytes(dir() / "corrupt_indexed.png", bytes);
        err.clear();
        auto img = load_image((dir() / "corrupt_indexed.png").string(), err);
        CHECK((!img || img->width == 5));
    }
}

TEST_CASE("tiny GIF and PNG files claiming huge frames are refused before their memory is taken", "[image][fuzz]") {
    // The file povtrace_file_fuzz found (tests/fuzz/file_fuzz.cpp): a 3x4 screen, then a
    // 26728 x 24933 frame with 9 bytes of LZW data; it held the reader for minutes, 1.3 GB.
    const unsigned char gif[] = {0x47, 0x49, 0x46, 0x38, 0x39, 0x61, 0x03, 0x00, 0x04, 0x00, 0x81, 0x00, 0x00, 0xff,
                                 0x00, 0x00, 0x00, 0xff, 0x00, 0x00, 0x00, 0xff, 0x0a, 0x14, 0x1e, 0x21, 0xf9, 0x04,
                                 0x01, 0x00, 0x02, 0x01, 0x00, 0x2c, 0x00, 0x00, 0x00, 0x00, 0x68, 0x68, 0x65, 0x61,
                                 0x00, 0x02, 0x08, 0xc4, 0x28, 0x31, 0x20, 0x46, 0x2d, 0x41, 0x01, 0x00, 0x3b};
    std::string err;
    CHECK_FALSE(pov::tex::parse_gif_indices(std::vector<uint8_t>(std::begin(gif), std::end(gif)), err));
    CHECK(err == "corrupt or truncated GIF");
    // The same frame at 2 x 2 is read: the bound refuses only what the data cannot fill.
    std::vector<uint8_t> small(std::begin(gif), std::end(gif));
    small[38] = 2; small[39] = 0; small[40] = 2; small[41] = 0;
    auto ok = pov::tex::parse_gif_indices(small, err);
    REQUIRE(ok);
    CHECK(ok->width == 2);
    CHECK(ok->indices.size() == 4);

    // An indexed PNG whose header claims 16384 x 16384 pixels over 10 bytes of IDAT.
    const auto be32 = [](std::vector<uint8_t>& v, uint32_t x) {
        for (int s = 24; s >= 0; s -= 8) v.push_back(uint8_t(x >> s));
    };
    const auto chunk = [&](std::vector<uint8_t>& v, const char* type, const std::vector<uint8_t>& data) {
        be32(v, uint32_t(data.size()));
        v.insert(v.end(), type, type + 4);
        v.insert(v.end(), data.begin(), data.end());
        be32(v, 0);  // the CRC is not checked by the palette reader
    };
    std::vector<uint8_t> png = {137, 80, 78, 71, 13, 10, 26, 10};
    std::vector<uint8_t> ihdr;
    be32(ihdr, 16384);
    be32(ihdr, 16384);
    ihdr.insert(ihdr.end(), {8, 3, 0, 0, 0});
    chunk(png, "IHDR", ihdr);
    chunk(png, "PLTE", {255, 0, 0});
    chunk(png, "IDAT", {0x78, 0x9c, 0x63, 0x00, 0x00, 0x00, 0x01, 0x00, 0x01, 0x00});
    chunk(png, "IEND", {});
    CHECK_FALSE(pov::tex::parse_png_info(png, err));
    CHECK(err == "corrupt or truncated image data");
}
