// camera_spherical.pov -- the camera_world.inc surroundings through a spherical camera.
// Demonstrates: spherical with angle 360, 150 (horizontal, vertical), after a rotate.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
#include "camera_world.inc"
camera { spherical location <0, 0.5, 0> look_at <0, 0.5, 1> angle 360, 150 rotate y * 20 }
