// mirrors.pov -- benchmark: inter-reflections between two facing mirrors (a hall of mirrors)
// plus reflective spheres; max_trace_level 12.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }
camera { location <0.5, 1.5, -3.4> look_at <-0.9, 1.0, 1> angle 65 }
background { rgb <0.4, 0.5, 0.7> }
light_source { <2, 5, -2> rgb 1 }
light_source { <-3, 3, -4> rgb 0.3 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.3 scale 0.5 } finish { reflection 0.1 } }
#declare Mirror = finish { ambient 0 diffuse 0.02 reflection 0.92 phong 0.3 }
box { <-2.0, 0, -4>, <-1.9, 2.5, 4> pigment { rgb <0.9, 0.95, 0.95> } finish { Mirror } }
box { < 1.9, 0, -4>, < 2.0, 2.5, 4> pigment { rgb <0.95, 0.95, 0.9> } finish { Mirror } }
sphere { <-0.8, 0.6, 0.5>, 0.6 pigment { rgb <0.9, 0.25, 0.2> } finish { reflection 0.5 phong 0.8 } }
sphere { < 0.7, 0.45, 1.4>, 0.45 pigment { rgb <0.2, 0.6, 0.9> } finish { reflection 0.6 phong 0.8 } }
sphere { < 0.3, 1.5, 2.5>, 0.5 pigment { rgb 0.95 } finish { ambient 0 diffuse 0.05 reflection 0.95 } }
torus { 0.5, 0.12 rotate x*70 translate <-0.2, 0.6, -0.6> pigment { rgb <0.9, 0.8, 0.2> } finish { reflection 0.4 phong 0.6 } }
cylinder { <1.3, 0, 0.3>, <1.3, 2, 0.3>, 0.15 pigment { rgb <0.3, 0.9, 0.35> } finish { phong 0.5 } }
