// Item 7a, lit: the same thin torus from 1e4 major radii with a light, so wrong roots show as
// shading noise (a pixel off its four equal neighbours by > 0.1) as well as holes.
#version 3.7;
global_settings { assumed_gamma 1 }
background { color rgb 0 }
camera { location <0, 2000, -10000> look_at <0, 0, -1> angle 0.00012 }
light_source { <3000, 8000, -9000> color rgb 1 }
torus { 1, 0.001 pigment { color rgb 1 } finish { ambient 0.1 diffuse 0.9 } }
