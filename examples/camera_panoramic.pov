// camera_panoramic.pov -- the camera_world.inc surroundings through a panoramic camera.
// Demonstrates: panoramic (180 degrees around the up axis, tan vertically).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
#include "camera_world.inc"
camera { panoramic location <0, 0.5, 0> look_at <0, 0.5, 1> }
