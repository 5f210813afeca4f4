// camera_cylinder3.pov -- the camera_world.inc surroundings through a cylinder 3 camera.
// Demonstrates: cylinder 3 (vertical axis, rays from a vertical line) with angle 300.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
#include "camera_world.inc"
camera { cylinder 3 location <0, 0.5, 0> look_at <0, 0.5, 1> angle 300 up y * 3 }
