// image_map_palette.pov -- a palette image (PNG) with filter and transmit per palette index,
// and map_type 5 (torus, major radius 1) on a torus.
// The images are made by images/make_images.sh.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.2, -6> look_at <0, 0.8, 0> angle 45 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-4, 8, -10> rgb 1 }
plane { y, 0 pigment { checker rgb 0.85, rgb 0.5 } }

box { <0, 0, 0>, <1, 1, 0.1>
  pigment { image_map { png "images/palette.png" filter 0, 0.8 transmit 1, 0.5 } }
  scale 2 translate <-2.6, 0.05, 0> }
torus { 1, 0.35
  pigment { image_map { png "images/stripes.png" map_type 5 interpolate 2 } }
  finish { phong 0.5 }
  rotate x * -30 translate <1.3, 1.1, 0> }
