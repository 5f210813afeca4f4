// camera_normal.pov -- the camera_world.inc surroundings through a perspective camera with a normal{} camera.
// Demonstrates: camera normal { bumps } perturbing every ray direction.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
#include "camera_world.inc"
camera { location <0, 0.5, 0> look_at <0, 0.3, 1> angle 100 normal { bumps 0.3 scale 0.1 } }
