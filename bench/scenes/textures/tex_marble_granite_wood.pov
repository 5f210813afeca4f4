// Texture bench (issue 12): marble, granite and wood with turbulence on a floor and spheres.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> angle 50 }
light_source { <-6, 10, -8> rgb 1 }
plane { y, 0 pigment { marble turbulence 1.2 octaves 6 color_map { [0 rgb <0.9, 0.85, 0.8>] [0.6 rgb <0.5, 0.45, 0.4>] [1 rgb 0.1] } scale 1.5 } }
sphere { <-2.4, 1, 0>, 1 pigment { granite scale 0.8 color_map { [0 rgb 0.9] [0.4 rgb <0.6, 0.5, 0.5>] [1 rgb 0.1] } } finish { specular 0.4 } }
sphere { <0, 1, 0>, 1 pigment { wood turbulence 0.1 octaves 4 scale 0.15 rotate <80, 20, 0> } finish { phong 0.3 } }
sphere { <2.4, 1, 0>, 1 pigment { agate scale 0.5 } }
