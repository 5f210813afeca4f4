// image_bump_pattern.pov -- bump_map (a PGM height field as a normal, bump_size) and
// image_pattern (an image's grey value, or its alpha with use_alpha, as a pattern: here with a
// colour_map and in a texture_map).
// The images are made by images/make_images.sh.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.3, -6> look_at <0, 0.9, 0> angle 50 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-5, 6, -10> rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }

box { <0, 0, 0>, <1, 1, 0.2>
  pigment { rgb <0.9, 0.7, 0.4> }
  normal { bump_map { pgm "images/bumps.pgm" interpolate 2 bump_size 2 } }
  finish { phong 0.6 }
  scale 1.6 translate <-3.2, 0.1, 0> }
box { <0, 0, 0>, <1, 1, 0.2>
  pigment { image_pattern { png "images/tiles.png" interpolate 2 }
            color_map { [0 rgb <0.1, 0.1, 0.4>] [0.5 rgb <0.9, 0.3, 0.1>] [1 rgb 1] } }
  scale 1.6 translate <-0.8, 0.1, 0> }
box { <0, 0, 0>, <1, 1, 0.2>
  texture { image_pattern { png "images/mask.png" use_alpha }
            texture_map { [0 pigment { rgb <0.2, 0.8, 0.3> }] [1 pigment { rgb <0.8, 0.2, 0.6> } finish { phong 1 }] } }
  scale 1.6 translate <1.6, 0.1, 0> }
