// image_map_spherical.pov -- image_map map_type 1 (spherical): the image wraps once around a
// unit sphere at the origin (u around y, v from the south to the north pole). Left: JPEG,
// no interpolation; right: PNG with interpolate 2, rotated.
// The images are made by images/make_images.sh.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.5, -6> look_at <0, 1, 0> angle 45 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-4, 8, -10> rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }

sphere { 0, 1
  pigment { image_map { jpeg "images/stripes.jpg" map_type 1 } }
  translate <-1.2, 1, 0> }
sphere { 0, 1
  pigment { image_map { png "images/stripes.png" map_type 1 interpolate 2 } rotate <30, 40, 0> }
  finish { phong 0.6 }
  translate <1.2, 1, 0> }
