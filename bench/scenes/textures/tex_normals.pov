// Texture bench (issue 12): bumps, wrinkles, dents and a numerical-gradient normal (granite).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> angle 50 }
light_source { <-6, 10, -8> rgb 1 }
plane { y, 0 pigment { rgb 0.7 } normal { bumps 0.8 scale 0.3 } }
sphere { <-2.4, 1, 0>, 1 pigment { rgb <0.8, 0.5, 0.3> } normal { wrinkles 1 scale 0.3 } finish { specular 0.5 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.4, 0.6, 0.8> } normal { dents 1.5 scale 0.2 } finish { phong 0.5 } }
sphere { <2.4, 1, 0>, 1 pigment { rgb <0.6, 0.8, 0.5> } normal { granite 0.6 scale 0.6 } finish { specular 0.4 } }
