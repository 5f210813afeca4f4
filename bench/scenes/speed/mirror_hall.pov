// mirror_hall.pov -- speed bench (issue 20): a hall of facing mirrors, deep reflection.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 16 }
camera { location <0.3, 1.4, -3.5> look_at <0, 1, 2> angle 60 }
background { rgb 0.2 }
light_source { <0, 3.5, 0> rgb 1 }
light_source { <1.5, 2, -3> rgb 0.4 }
plane { y, 0 pigment { checker rgb 0.85, rgb 0.15 scale 0.5 } finish { reflection 0.1 } }
plane { y, 4 pigment { rgb 0.9 } }
#declare M = finish { ambient 0 diffuse 0.05 reflection 0.92 specular 0.3 }
box { <-2.5, 0, 4>, <2.5, 4, 4.1> pigment { rgb 1 } finish { M } }
box { <-2.5, 0, -4.1>, <2.5, 4, -4> pigment { rgb 1 } finish { M } }
box { <-2.6, 0, -4>, <-2.5, 4, 4> pigment { rgb <0.9, 0.95, 1> } finish { M } }
box { <2.5, 0, -4>, <2.6, 4, 4> pigment { rgb <1, 0.95, 0.9> } finish { M } }
sphere { <0, 0.6, 0.5>, 0.6 pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.8 reflection 0.2 } }
cylinder { <-1, 0, 1.5>, <-1, 1.8, 1.5>, 0.2 pigment { rgb <0.2, 0.7, 0.3> } finish { phong 0.5 } }
cone { <1, 0, 1.2>, 0.4, <1, 1.2, 1.2>, 0 pigment { rgb <0.2, 0.3, 0.9> } finish { phong 0.5 } }
