// isosurface.pov -- isosurface { function {...} } with POV-Ray's internal functions.
// Demonstrates: f_rounded_box displaced by f_noise3d (a user expression over internal
// functions), f_torus in a sphere container, a user function with parameters called inside
// another (#declare Blob2 = function(a, b, c, r) {...}), sum() over three spheres, a box
// container cutting an f_sphere (the container wall is drawn: closed), and an f_helix1 spring.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 3.2, -7> look_at <0, 0.8, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

#declare Bumpy = function { f_rounded_box(x, y, z, 0.15, 0.6, 0.5, 0.5) - f_noise3d(x * 5, y * 5, z * 5) * 0.08 }
isosurface { function { Bumpy(x, y, z) } contained_by { box { -0.8, 0.8 } } max_gradient 1.8
  pigment { rgb <0.9, 0.6, 0.2> } finish { phong 0.5 } rotate y*25 translate <-2.3, 0.6, 0.9> }

isosurface { function { f_torus(x, y, z, 0.55, 0.2) } contained_by { sphere { 0, 0.8 } }
  pigment { rgb <0.3, 0.5, 0.9> } finish { phong 0.6 } rotate x*-50 translate <-0.5, 0.8, 1.6> }

#declare Ball = function(a, b, c, r) { sqrt(a * a + b * b + c * c) - r }
isosurface {
  function { min(Ball(x - 0.35, y, z, 0.35), Ball(x + 0.35, y, z, 0.35), Ball(x, y - 0.45, z, 0.3)) }
  contained_by { box { <-0.8, -0.5, -0.5>, <0.8, 0.8, 0.5> } }
  pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.6 } translate <1.2, 0.5, 1.8> }

isosurface {  // sum() of three Gaussian blobs along x
  function { 0.6 - sum(i, -1, 1, exp(-8 * ((x - i * 0.45) * (x - i * 0.45) + y * y + z * z))) }
  contained_by { box { <-1.1, -0.5, -0.5>, <1.1, 0.5, 0.5> } } max_gradient 3.5
  pigment { rgb <0.8, 0.3, 0.6> } finish { phong 0.6 } translate <2.6, 0.5, -0.2> }

isosurface {  // a sphere cut by its box: the walls are drawn
  function { f_sphere(x, y, z, 0.6) } contained_by { box { -0.45, 0.45 } }
  pigment { rgb <0.9, 0.9, 0.3> } rotate <30, 40, 0> translate <2.5, 0.6, 1.6> }

isosurface {  // a spring: f_helix1 (two strands, period 3, minor 0.08, major 0.35)
  function { f_helix1(x, y, z, 2, 3, 0.08, 0.35, 1, 1, 0) }
  contained_by { box { <-0.5, -0.6, -0.5>, <0.5, 0.6, 0.5> } } max_gradient 2.5
  pigment { rgb <0.8, 0.8, 0.85> } finish { phong 0.8 } translate <-0.4, 0.6, -1.2> }
