// camera_omnimax.pov -- the camera_world.inc surroundings through a omnimax camera.
// Demonstrates: omnimax (180 degree dome projection, black outside its disc, 4:3 aspect).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
#include "camera_world.inc"
camera { omnimax location <0, 0.5, 0> look_at <0, 0.8, 1> right x * 4/3 up y }
