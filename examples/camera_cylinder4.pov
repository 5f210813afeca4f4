// camera_cylinder4.pov -- the camera_world.inc surroundings through a cylinder 4 camera.
// Demonstrates: cylinder 4 (horizontal axis, rays from a horizontal line) with angle 220.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
#include "camera_world.inc"
camera { cylinder 4 location <0, 0.5, 0> look_at <0, 0.5, 1> angle 220 right x * 4 }
