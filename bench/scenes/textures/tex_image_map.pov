// Texture bench (issue 12): image maps (planar, spherical) and a bump map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> angle 50 }
light_source { <-6, 10, -8> rgb 1 }
plane { y, 0 pigment { image_map { png "plasma2.png" interpolate 2 } rotate 90*x scale 3 } }
sphere { <-1.5, 1, 0>, 1 pigment { image_map { png "povmap.png" map_type 1 interpolate 2 } } finish { specular 0.3 } }
sphere { <1.5, 1, 0>, 1 pigment { rgb 0.8 } normal { bump_map { png "bumpmap_.png" map_type 1 interpolate 2 } bump_size 3 } }
