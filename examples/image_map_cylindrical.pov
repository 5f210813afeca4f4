// image_map_cylindrical.pov -- image_map map_type 2 (cylindrical): the image wraps around the
// y axis, one turn, y from 0 to 1 up the image. Left: TGA on a cylinder; right: PPM (map_type 2,
// `once`: clear above and below) on a cylinder in front of a pillar.
// The images are made by images/make_images.sh.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.6, -6> look_at <0, 1, 0> angle 45 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-4, 8, -10> rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }

cylinder { <0, 0.01, 0>, <0, 1, 0>, 0.8
  pigment { image_map { tga "images/stripes.tga" map_type 2 } rotate y * 20 }
  scale <1, 2, 1> translate <-1.2, 0, 0> }
cylinder { <0, 0.01, 0>, <0, 1, 0>, 0.8
  pigment { image_map { ppm "images/tiles.ppm" map_type 2 once interpolate 2 } scale <1, 0.5, 1> translate y * 0.25 }
  scale <1, 2, 1> translate <1.2, 0, 0> }
cylinder { <1.2, 0, 0.5>, <1.2, 2.5, 0.5>, 0.2 pigment { rgb <0.9, 0.8, 0.3> } }
