#pragma once
#include <memory>

#include "scene/color.hpp"
#include "scene/diagnostic.hpp"
#include "scene/photons.hpp"

namespace pov {

struct Object;

struct AreaLight {
    Vec3 axis1{1.0, 0.0, 0.0}, axis2{0.0, 0.0, 1.0};
    int size1 = 1, size2 = 1;
    // subdivision level: split while below it (or while corners differ). Without `adaptive`
    // POV-Ray 3.7 uses 100 (point.cpp), i.e. every grid point is tested (docs/blender.md)
    int adaptive = 100;
    bool jitter = false;
    bool circular = false;
    bool orient = false;
};

struct Light {
    Vec3 location{0.0};  // world space (transforms already applied)
    RGB color{1.0};
    bool spotlight = false;
    bool parallel = false;
    bool cylinder = false;  // cylinder light: radius/falloff are distances from the axis
    Vec3 point_at{0.0, 0.0, 1.0};
    double radius = 30.0, falloff = 45.0, tightness = 0.0;  // spotlight half-angles, degrees
    bool shadowless = false;
    double fade_distance = 0.0, fade_power = 0.0;
    bool area = false;
    AreaLight area_light;  // axes in world space
    // area_illumination: shade with every lightlet's own direction and attenuation (POV-Ray
    // 3.7's full area lighting) instead of from the centre.
    bool area_illumination = false;
    bool media_interaction = true;   // lights media (scattering) along view rays
    bool media_attenuation = false;  // atmospheric media dim its shadow rays
    // projected_through { object }: light only along shadow rays that cross this object
    // (world space, not part of the scene's objects).
    std::shared_ptr<const Object> projected_through;
    LightPhotons photons;  // scene/photons.hpp
    // The light_group it belongs to (ObjectFlags::light_group), or -1: a global light.
    int group = -1;
    SourceLoc where;
};

}  // namespace pov
