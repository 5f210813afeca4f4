// camera_cylinder2.pov -- the camera_world.inc surroundings through a cylinder 2 camera.
// Demonstrates: cylinder 2 (horizontal axis, rays from one point) with angle 200.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
#include "camera_world.inc"
camera { cylinder 2 location <0, 0.5, 0> look_at <0, 0.5, 1> angle 200 right x * 3 }
