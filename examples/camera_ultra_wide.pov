// camera_ultra_wide.pov -- the camera_world.inc surroundings through a ultra_wide_angle camera.
// Demonstrates: ultra_wide_angle with angle 160 and a turned look_at.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
#include "camera_world.inc"
camera { ultra_wide_angle location <0, 0.5, 0> look_at <1, 0.3, 2> angle 160 }
