// Texture bench (issue 12): crackle as pigment and normal, with turbulence.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> angle 50 }
light_source { <-6, 10, -8> rgb 1 }
plane { y, 0 pigment { crackle turbulence 0.2 color_map { [0 rgb 0.1] [0.05 rgb 0.9] [1 rgb 0.6] } scale 0.6 } }
sphere { <-1.5, 1, 0>, 1 pigment { crackle solid scale 0.3 } }
sphere { <1.5, 1, 0>, 1 pigment { rgb <0.7, 0.6, 0.5> } normal { crackle 1.5 scale 0.25 } finish { specular 0.4 } }
