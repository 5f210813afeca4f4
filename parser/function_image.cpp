// image_map / bump_map / image_pattern / material_map { function W, H { ... } }: an image
// computed from a function, POV-Ray 3.7 parser/parstxtr.cpp (Parse_Image, Make_Pattern_Image).
// W and H are rounded to whole pixels; pixel (j, i), i from the top row, holds the function at
// <j / (W - 1), i / (H - 1), 0>. A float function gives a 16-bit grey image, a pigment function
// (five components) a 16-bit RGBA one with alpha 1 - transmit (its filter is dropped, as
// POV-Ray's RGBA images drop it). Values are clipped to [0, 1] and rounded to 1/65535; the
// image is linear (no gamma). docs/textures.md, "Images from functions".
#include <algorithm>
#include <cmath>

#include "parser/parser.hpp"
#include "tracer/function/program.hpp"
#include "tracer/texture/image_map.hpp"

namespace pov::parse {

namespace {
float quantise16(double v) {
    const float x = std::clamp(float(v), 0.0f, 1.0f);
    return float(std::floor(x * 65535.0f + 0.5f)) / 65535.0f;
}
}  // namespace

std::shared_ptr<const tex::ImageMap> Parser::parse_function_image(const Token& kw) {
    const Token wt = peek();
    const int w = int(parse_float() + 0.5);
    optional_comma();
    const Token ht = peek();
    const int h = int(parse_float() + 0.5);
    if (w < 1 || w > 16384) error(wt, "the width of a function image must be 1 to 16384 pixels");
    if (h < 1 || h > 16384) error(ht, "the height of a function image must be 1 to 16384 pixels");
    if (!peek().is('{')) error(peek(), "missing { after the size of a function image");
    const auto f = parse_function(kw);
    if (!f->unsupported.empty()) unsupported(kw, f->unsupported, " (in a function image)");
    const fn::Function& fun = *f->fn;
    const bool pigment = fun.components() == 5;
    if (fun.components() != 1 && !pigment) error(kw, "unsupported function type in function image");
    fn::CompileOptions o;
    o.noise_generator = scene_.settings.noise_generator;
    std::shared_ptr<const fn::Program> prog;
    try {
        prog = fn::compile(fun, o);
    } catch (const std::runtime_error& e) {
        error(kw, e.what());
    }
    tex::ImageData img;
    img.width = w;
    img.height = h;
    img.channels = pigment ? 4 : 1;
    img.is_gray = !pigment;
    img.has_alpha = pigment;
    img.bits_per_sample = 16;
    img.pixels.resize(std::size_t(w) * std::size_t(h) * 4);
    // POV-Ray divides by (size - 1): a size of 1 puts the one pixel at 0 / 0, which is NaN.
    for (int i = 0; i < h; ++i) {
        for (int j = 0; j < w; ++j) {
            const double args[3] = {double(j) / double(w - 1), double(i) / double(h - 1), 0.0};
            float* px = &img.pixels[(std::size_t(i) * std::size_t(w) + std::size_t(j)) * 4];
            if (pigment) {
                double c[5] = {0, 0, 0, 0, 0};
                prog->eval_vector(args, c);
                px[0] = quantise16(c[0]);
                px[1] = quantise16(c[1]);
                px[2] = quantise16(c[2]);
                px[3] = quantise16(1.0 - double(float(c[4])));
            } else {
                const float g = quantise16(prog->eval(args));
                px[0] = px[1] = px[2] = g;
                px[3] = 1.0f;
            }
        }
    }
    return std::make_shared<const tex::ImageMap>(tex::make_image_map(img, false));
}

}  // namespace pov::parse
