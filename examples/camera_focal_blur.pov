// Focal blur on the other camera types (the clock picks one): 0 orthographic, 1 cylinder 3,
// 2 spherical. POV-Ray's JitterCameraRay starts every blurred ray at the camera location
// plus its aperture offset, whatever the projection: the orthographic and cylinder 3 cameras
// lose their spread of origins, so what they show is a blurred view from the location.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J (+K0 .. +K2)
#version 3.7;
#include "camera_world.inc"
camera {
  #switch (clock)
  #case (0) orthographic location <0, 2, -6> look_at <0, 0.5, 0> right x * 8 up y * 6 #break
  #case (1) cylinder 3 location <0, 0.5, 0> look_at <0, 0.5, 1> angle 180 #break
  #else spherical location <0, 0.5, 0> look_at <0, 0.5, 1> angle 300, 120
  #end
  aperture 0.3 blur_samples 12 focal_point <0, 0.5, 3>
}
