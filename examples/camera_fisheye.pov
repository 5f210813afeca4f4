// camera_fisheye.pov -- the camera_world.inc surroundings through a fisheye camera.
// Demonstrates: fisheye angle 200 (the corners outside its image circle stay black).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
#include "camera_world.inc"
camera { fisheye location <0, 0.5, 0> look_at <0, 0.5, 1> right x * 4/3 up y angle 200 }
