// POV-Ray 3.7's image gamma rules against POV-Ray itself: image_gamma/povray_values.txt holds
// the linear values POV-Ray 3.7 gives the two pixels (grey codes 128 and 8) of each test image
// through an image_map, per file format, image `gamma` and scene assumed_gamma (made by
// image_gamma/make_povray_values.sh; POV-Ray's output is half-float EXR, hence the tolerance).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "tracer/texture/image.hpp"

using namespace pov::tex;

TEST_CASE("image gamma decoding matches POV-Ray 3.7 per format, gamma and assumed_gamma", "[image]") {
    const std::string folder = POVTRACE_SOURCE_DIR "/tests/unit/texture/image_gamma/";
    std::ifstream in(folder + "povray_values.txt");
    REQUIRE(in);
    std::string line;
    int rows = 0;
    double worst = 0.0;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string file, gamma;
        double assumed = 0, expect[2] = {};
        if (!(s >> file >> gamma >> assumed >> expect[0] >> expect[1])) continue;
        ++rows;
        std::string err;
        auto img = load_image(folder + file, err);
        INFO(line << "  " << err);
        REQUIRE(img);
        REQUIRE(img->width == 2);
        ImageGammaOptions o;
        o.type = *image_type_from_extension(file);
        o.working_gamma = assumed;
        if (gamma == "srgb") o.user_gamma = GammaCurve::srgb();
        else if (gamma != "-") o.user_gamma = GammaCurve::power(std::stod(gamma));
        decode_image(*img, resolve_image_decoding(*img, o));
        for (int x = 0; x < 2; ++x) {
            // Our values are in the working space; POV-Ray wrote linear light.
            const double v = img->at(x, 0)[0];
            const double linear = assumed == 1.0 ? v : std::pow(v, assumed);
            const double err_rel = std::fabs(linear - expect[x]) / std::max(expect[x], 1e-3);
            worst = std::max(worst, err_rel);
            INFO("pixel " << x << ": ours " << linear << ", POV-Ray " << expect[x]);
            CHECK(err_rel < 2e-3);
        }
    }
    CHECK(rows == 50);
    std::printf("image gamma: %d POV-Ray renders, largest relative difference %.3g\n", rows, worst);
}
