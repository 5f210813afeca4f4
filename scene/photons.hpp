#pragma once
// Photon-mapping settings of a scene (docs/photons.md): global_settings { photons { } },
// object photons { } and light_source photons { }.
#include <string>

namespace pov {

// A tri-state photon flag: not written, `on`, `off` (POV-Ray keeps an "on" and an "off" bit).
enum class PhotonSwitch : signed char { Unset = 0, On = 1, Off = -1 };

struct ObjectPhotons {
    bool target = false;
    double spacing_mult = 1.0;  // `target N`: this object's spacing multiplier
    PhotonSwitch refraction = PhotonSwitch::Unset;
    PhotonSwitch reflection = PhotonSwitch::Unset;
    bool pass_through = false;
    bool collect = true;  // `collect off`: the object neither stores nor shows photons
};

struct LightPhotons {
    PhotonSwitch refraction = PhotonSwitch::Unset;
    PhotonSwitch reflection = PhotonSwitch::Unset;
    bool area_light = false;
};

struct PhotonSettings {
    bool enabled = false;  // a photons{} block with a maximum gather count > 0
    double spacing = 1.0;  // surface separation
    int count = 0;         // `count`: spacing derived from this estimate when > 0
    int gather_min = 20, gather_max = 100;
    int media_steps = 0;  // `media N[, factor]`: media photons (0: off)
    double media_factor = 1.0;
    double jitter = 0.4;
    int max_trace_level = -1;  // -1: the scene's max_trace_level
    double adc_bailout = -1.0; // -1: the scene's adc_bailout
    double autostop = 0.5;
    double expand_tolerance = 0.2;
    int expand_min = 35;
    double radius = -1.0, radius_mult = 1.0;  // surface gather radius (<= 0: estimated)
    double media_radius = -1.0, media_radius_mult = 1.0;
    std::string save_file, load_file;
};

}  // namespace pov
