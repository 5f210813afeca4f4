// camera_cylinder1.pov -- the camera_world.inc surroundings through a cylinder 1 camera.
// Demonstrates: cylinder 1 (vertical axis, rays from one point) with angle 270.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
#include "camera_world.inc"
camera { cylinder 1 location <0, 0.5, 0> look_at <0, 0.5, 1> angle 270 up y * 2 }
