#pragma once
#include <optional>
#include <string>
#include <vector>

#include "scene/atmosphere.hpp"
#include "scene/camera.hpp"
#include "scene/light.hpp"
#include "scene/object.hpp"
#include "scene/radiosity.hpp"

namespace pov {

struct GlobalSettings {
    std::optional<double> assumed_gamma;  // unset: see Scene::working_gamma()
    int max_trace_level = 5;
    double adc_bailout = 1.0 / 255.0;
    RGB ambient_light{1.0};
    RGB irid_wavelength{0.70, 0.52, 0.48};
    int number_of_waves = 10;  // sources of the waves and ripples patterns  // irid's wavelengths (POV-Ray 3.7's defaults)
    PhotonSettings photons;  // scene/photons.hpp
    int noise_generator = 2;  // global_settings noise_generator (1 for #version < 3.5)
    RadiositySettings radiosity;  // global_settings radiosity{} (docs/radiosity.md)
};

struct Scene {
    std::vector<Object> objects;  // top level, in file order
    std::vector<Light> lights;
    Camera camera;
    RGBFT background{RGB(0.0), 0.0, 1.0};  // POV-Ray: black, fully transmitting (alpha 0)
    GlobalSettings settings;
    Atmosphere atmosphere;  // sky_sphere, fogs, rainbows
    std::vector<Media> atmospheric_media;  // top-level media{} (docs/media.md)
    double version = 3.7;  // the #version in force at the end of parsing

    // The gamma of the colours written in the file: assumed_gamma if given; 1.0 for
    // #version >= 3.7; for older versions no gamma handling at all (nullopt).
    std::optional<double> working_gamma() const {
        if (settings.assumed_gamma) return settings.assumed_gamma;
        if (version >= 3.7) return 1.0;
        return std::nullopt;
    }
};

}  // namespace pov
