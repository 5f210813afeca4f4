// height_field { <image type> "file" | pot "file" | function W, H { ... } [water_level w] [smooth]
// [hierarchy [bool]] }: the heights (0..65535) as POV-Ray 3.7 computes them (docs/shapes.md,
// "height_field heights").
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "parser/shapes.hpp"
#include "tracer/function/program.hpp"
#include "tracer/texture/gif_palette.hpp"
#include "tracer/texture/image.hpp"

namespace pov::parse {

namespace {

// A float stored into a 16-bit image channel the way POV-Ray's build does it: value * 65535 in
// single precision, truncated toward zero to a 32-bit integer and kept to its low 16 bits
// (so -0.1 becomes 58983 and 1.2 becomes 13106: no clipping; checked against POV-Ray 3.7).
std::uint16_t store16(float v) {
    const float s = v * 65535.0f;
    if (!(s > -2147483648.0f && s < 2147483648.0f)) return 0;  // x86's "integer indefinite"
    return std::uint16_t(std::uint32_t(std::int32_t(s)));
}

// And read back: value / 65535 in single precision.
float load16(std::uint16_t v) { return float(v) / 65535.0f; }

// A grey 16-bit sample to a height: (gray * 65535) truncated.
double gray16_height(std::uint16_t v) { return std::trunc(double(load16(v) * 65535.0f)); }

// function W, H { ... }: pixel (j, i) of a W x H image (row i from the top) is the function at
// (j / (W-1), i / (H-1), 0); a float function fills a grey image, a pigment function an RGBA
// one whose height is POV-Ray's grey of the colour (0.297, 0.589, 0.114) times 65535.
std::vector<double> function_heights(Parser& p, const Token& kw, int& w, int& h) {
    const Token wt = p.peek();
    const double wf = p.parse_float();
    p.optional_comma();
    const double hf = p.parse_float();
    w = int(wf + 0.5);
    h = int(hf + 0.5);
    if (w < 2 || h < 2 || w > 65536 || h > 65536)
        p.error(wt, "a height_field function needs a size of at least 2 x 2 (and at most 65536)");
    const Token open = p.peek();
    if (!open.is('{')) p.error(open, "missing { after the size of a height_field function");
    const auto fv = p.parse_function(kw);
    if (!fv->unsupported.empty()) p.unsupported_stop(kw, fv->unsupported);
    const fn::Function& f = *fv->fn;
    const bool pigment = f.kind == fn::Kind::Pigment;
    if (!pigment && f.components() != 1) p.error(kw, "unsupported function type in a height_field function");
    if (f.arity() != 3 && !pigment) p.error(kw, "a height_field function takes x, y, z (this one takes " + std::to_string(f.arity()) + ")");
    std::shared_ptr<const fn::Program> prog;
    try {
        prog = fn::compile(f, fn::CompileOptions{p.noise_generator(), true});
    } catch (const std::runtime_error& e) {
        p.error(kw, e.what());
    }
    std::vector<double> out(std::size_t(w) * std::size_t(h));
    for (int i = 0; i < h; ++i) {
        const double y = double(i) / double(h - 1);
        for (int j = 0; j < w; ++j) {
            const double args[3] = {double(j) / double(w - 1), y, 0.0};
            double v;
            if (pigment) {
                double c[5] = {0, 0, 0, 0, 0};
                prog->eval_vector(args, c);
                const float r = load16(store16(float(c[0]))), g = load16(store16(float(c[1]))),
                            b = load16(store16(float(c[2])));
                v = std::trunc((0.297 * r + 0.589 * g + 0.114 * b) * 65535.0f);
            } else {
                v = gray16_height(store16(float(prog->eval(args))));
            }
            out[std::size_t(i) * std::size_t(w) + std::size_t(j)] = std::clamp(v, 0.0, 65535.0);
        }
    }
    return out;
}

// pot "file": a GIF twice as wide as the field; the left half's palette index is the high
// byte of each height, the right half's the low byte (the palette is not used).
std::vector<double> pot_heights(Parser& p, int& w, int& h) {
    const Token name_tok = p.peek();
    const std::string name = p.parse_string();
    std::string path = p.find_file(name);
    if (path.empty() && name.find('.') == std::string::npos) path = p.find_file(name + ".pot");
    if (path.empty()) p.error(name_tok, "cannot find height_field pot file \"" + name + "\"");
    std::string err;
    const auto gif = tex::read_gif_indices(path, err);
    if (!gif) p.error(name_tok, err);
    if (gif->width % 2 != 0) p.error(name_tok, "invalid width for a POT file (it must be even)");
    w = gif->width / 2;
    h = gif->height;
    if (w < 2 || h < 2) p.error(name_tok, "a height_field needs at least 2 x 2 heights");
    std::vector<double> out(std::size_t(w) * std::size_t(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t row = std::size_t(y) * std::size_t(gif->width);
            const unsigned v = unsigned(gif->indices[row + std::size_t(x)]) << 8 | gif->indices[row + std::size_t(x + w)];
            out[std::size_t(y) * std::size_t(w) + std::size_t(x)] = gray16_height(std::uint16_t(v));
        }
    return out;
}

// An image file: POV-Ray's image_height_at (backend/support/imageutil.cpp): palette index *
// 256, grey * 65535, 16-bit colour grey * 65535, 8-bit colour (red * 256 + green) * 255,
// truncated to 16 bits; no gamma.
std::vector<double> image_heights(Parser& p, int& w, int& h) {
    static const Kw types[] = {Kw::k_png, Kw::k_gif, Kw::k_tga, Kw::k_iff, Kw::k_ppm, Kw::k_pgm, Kw::k_jpeg,
                               Kw::k_tiff, Kw::k_sys, Kw::k_exr, Kw::k_hdr};
    static const char* exts[] = {".png", ".gif", ".tga", ".iff", ".ppm", ".pgm", ".jpg", ".tif", ".png", ".exr", ".hdr"};
    const char* ext = nullptr;
    for (std::size_t i = 0; i < std::size(types); ++i)
        if (p.accept(types[i])) {
            ext = exts[i];
            break;
        }
    const Token name_tok = p.peek();
    const std::string name = p.parse_string();
    std::string path = p.find_file(name);
    if (path.empty() && ext && name.find('.') == std::string::npos) path = p.find_file(name + ext);
    if (path.empty()) p.error(name_tok, "cannot find height_field image \"" + name + "\"");
    std::string err;
    const std::optional<tex::ImageData> img = tex::load_image(path, err);
    if (!img) p.error(name_tok, err);
    if (img->width < 2 || img->height < 2) p.error(name_tok, "a height_field image needs at least 2 x 2 pixels");
    w = img->width;
    h = img->height;
    std::vector<double> out(std::size_t(w) * std::size_t(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t k = std::size_t(y) * std::size_t(w) + std::size_t(x);
            const float* px = img->at(x, y);
            double v;
            if (img->indexed) v = double(img->indices[k]) * 256.0;
            else if (img->is_gray) v = double(px[0] * 65535.0f);
            else if (img->bits_per_sample > 8 || img->is_float)
                v = double(float(0.297 * px[0] + 0.589 * px[1] + 0.114 * px[2]) * 65535.0f);
            else v = (double(px[0]) * 256.0 + double(px[1])) * 255.0;
            out[k] = std::trunc(std::clamp(v, 0.0, 65535.0));
        }
    return out;
}

}  // namespace

Geometry parse_height_field(Parser& p, const Token& kw) {
    HeightField hf;
    std::vector<double> heights;
    if (const Token t = p.peek(); t.is(Kw::k_function)) {
        p.next();
        heights = function_heights(p, t, hf.w, hf.h);
    } else if (p.accept(Kw::k_pot)) {
        heights = pot_heights(p, hf.w, hf.h);
    } else {
        heights = image_heights(p, hf.w, hf.h);
    }
    hf.heights = std::make_shared<std::vector<double>>(std::move(heights));
    for (;;) {
        if (p.accept(Kw::k_water_level)) hf.water_level = p.parse_float();
        else if (p.accept(Kw::k_smooth)) hf.smooth = true;
        else if (p.accept(Kw::k_hierarchy)) p.optional_bool();
        else break;
    }
    (void)kw;
    return hf;
}

}  // namespace pov::parse
