// image_map_planar.pov -- image_map map_type 0 (planar, the default): the image spans <0,0>
// to <1,1> in x and y and repeats. Left: PNG, no interpolation; middle: the same file with
// interpolate 2 (bilinear) and `once` on a scaled box; right: TGA with filter all/transmit all.
// The images are made by images/make_images.sh.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.2, -6> look_at <0, 0.9, 0> angle 50 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-4, 8, -10> rgb 1 }
plane { y, 0 pigment { checker rgb 0.85, rgb 0.5 } }

box { <0, 0, 0>, <1, 1, 0.2>
  pigment { image_map { png "images/tiles.png" } }
  scale 1.6 translate <-3.2, 0.1, 0> }
box { <0, 0, 0>, <1, 1, 0.2>
  pigment { image_map { png "images/tiles.png" interpolate 2 once } scale 0.5 translate <0.25, 0.25, 0> }
  finish { phong 0.5 }
  scale 1.6 translate <-0.8, 0.1, 0> }
box { <0, 0, 0>, <1, 1, 0.2>
  pigment { image_map { tga "images/tiles.tga" filter all 0.4 transmit all 0.2 } scale 0.5 }
  scale 1.6 translate <1.6, 0.1, 0> }
