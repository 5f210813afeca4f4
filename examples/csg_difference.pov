// csg_difference.pov -- CSG difference.
// Demonstrates: difference { A B C } = A minus B minus C. Left: a cube with a
// spherical bite and a cylindrical hole through it; the cut faces take the texture
// of the child that made them (red sphere cut, blue hole). Right: a hollow sphere
// shell with a window cut out by a box, showing its inside (the orange rim is
// the box's cut face).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.2, -7> look_at <0, 0.9, 0> angle 45 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

difference {
  box { <-0.9, -0.9, -0.9>, <0.9, 0.9, 0.9> pigment { rgb <0.95, 0.9, 0.8> } }
  sphere { <0.9, 0.9, -0.9>, 0.8 pigment { rgb <0.9, 0.2, 0.1> } }
  cylinder { <0, 0, -2>, <0, 0, 2>, 0.4 pigment { rgb <0.2, 0.3, 0.9> } }
  finish { phong 0.3 }
  rotate y*-25
  translate <-1.6, 0.9, 0>
}
difference {
  sphere { 0, 1 pigment { rgb <0.3, 0.8, 0.4> } }
  sphere { 0, 0.85 pigment { rgb <0.95, 0.85, 0.3> } }
  box { <-0.5, 0, -2>, <2, 2, 0> pigment { rgb <0.9, 0.4, 0.1> } }
  finish { phong 0.4 }
  rotate y*20
  translate <1.6, 1.0, 0>
}
