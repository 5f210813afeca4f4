// default.pov -- an overview scene for povtrace.
// Demonstrates: a little of everything: a checker floor, matte and shiny spheres,
// a glass sphere (refraction + Fresnel reflection), a mirror ball, a CSG piece
// (a box with a sphere bite and a hole, difference), a cone and a torus, a
// gradient background wall, an area light for soft shadows and a point light.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J (render it larger for a nicer picture).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 3.0, -8> look_at <0, 0.9, 0> angle 54 }
background { rgb <0.55, 0.65, 0.85> }

light_source { <-6, 9, -6> rgb 0.8
  area_light <1.5, 0, 0>, <0, 0, 1.5>, 3, 3 adaptive 1 }
light_source { <6, 5, -8> rgb 0.35 }

plane { y, 0 pigment { checker rgb <0.92, 0.9, 0.85>, rgb <0.25, 0.32, 0.45> } finish { diffuse 0.8 } }
plane { z, 6 pigment { gradient y color_map { [0 rgb <0.95, 0.75, 0.45>] [1 rgb <0.45, 0.55, 0.85>] } scale 6 } }

// glass sphere
sphere { <-0.5, 1.0, -1.2>, 1.0
  pigment { rgbf <1, 1, 1, 0.96> }
  finish { ambient 0 diffuse 0.03 phong 0.8 phong_size 150 reflection { 0, 1 fresnel on } conserve_energy }
  interior { ior 1.5 }
}
// mirror ball
sphere { <1.9, 0.9, 0.6>, 0.9
  pigment { Black }
  finish { ambient 0 diffuse 0 reflection 0.85 phong 0.9 phong_size 120 }
}
// matte and shiny spheres
sphere { <-3.1, 0.5, 0.2>, 0.5 pigment { Red } finish { diffuse 0.8 } }
sphere { < 0.9, 0.4, -2.2>, 0.4 pigment { rgb <1, 0.75, 0.1> } finish { phong 0.8 specular 0.3 } }

// CSG: a cube with a spherical bite and a hole
difference {
  box { <-0.7, 0, -0.7>, <0.7, 1.4, 0.7> pigment { rgb <0.35, 0.7, 0.4> } }
  sphere { <0.7, 1.4, -0.7>, 0.6 pigment { rgb <0.95, 0.9, 0.7> } }
  cylinder { <0, 0.7, -1>, <0, 0.7, 1>, 0.3 pigment { rgb <0.95, 0.9, 0.7> } }
  finish { phong 0.3 }
  rotate y*-30
  translate <-2.3, 0, 1.8>
}
// cone and torus
cone { <0.3, 0, 2.6>, 0.6, <0.3, 1.8, 2.6>, 0 pigment { rgb <0.6, 0.3, 0.8> } finish { phong 0.5 } }
torus { 0.38, 0.13 rotate x*-60 translate <-1.7, 0.5, -2.9> pigment { rgb <0.9, 0.35, 0.2> } finish { phong 0.6 } }
