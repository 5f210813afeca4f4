// material_map.pov -- a texture per point from an image: a palette image (index 3 of three
// textures picks the last) on a box, an RGB image (int(red * 255) modulo the count; without
// interpolation, as the index of a blend of pixels is chaotic) on a sphere with map_type 1, the
// textures with their own pigment, normal and finish, moved by the material_map's transforms.
// The images are made by images/make_images.sh.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.9, 0> angle 45 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-4, 8, -10> rgb 1 }
plane { y, 0 pigment { rgb 0.6 } }
box { <0, 0, 0>, <1, 1, 0.1>
  texture { material_map { png "images/materials.png"
      texture { pigment { rgb <0.9, 0.2, 0.1> } }
      texture { pigment { gradient x color_map { [0 rgb <0.1, 0.3, 0.9>] [1 rgb 1] } scale 0.25 }
                finish { phong 0.8 } }
      texture { pigment { rgb <0.2, 0.8, 0.2> } normal { bumps 0.6 scale 0.05 } } } }
  scale 2 translate <-2.4, 0.2, 0> }
sphere { 0, 1
  texture { material_map { png "images/stripes.png" map_type 1
      texture { pigment { rgb <1, 0.8, 0.2> } finish { specular 0.6 } }
      texture { pigment { rgb 0.1 } finish { reflection 0.5 } }
      texture { pigment { checker rgb 1, rgb <0.5, 0, 0.5> scale 0.1 } } }
    rotate y * 30 }
  translate <1.2, 1.05, 0> }
