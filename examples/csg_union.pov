// csg_union.pov -- CSG union.
// Demonstrates: union { } of a box, a sphere and two cylinders into one object that is
// textured, rotated and placed as a whole (a simple "pawn + cross" pair). Each child
// keeps its own surfaces: a union removes nothing (compare csg_merge.pov). The right
// object's children have their own textures; the left one inherits the union's.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 0.9, 0> angle 45 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

// left: one texture for the whole union
union {
  box { <-0.7, 0, -0.7>, <0.7, 0.3, 0.7> }
  cylinder { <0, 0.3, 0>, <0, 1.4, 0>, 0.35 }
  sphere { <0, 1.6, 0>, 0.5 }
  pigment { rgb <0.9, 0.6, 0.2> }
  finish { phong 0.6 }
  rotate y*30
  translate <-1.6, 0, 0>
}

// right: a cross of three cylinders, each child with its own colour
union {
  cylinder { <-1, 0, 0>, <1, 0, 0>, 0.25 pigment { rgb <0.9, 0.15, 0.1> } }
  cylinder { <0, -1, 0>, <0, 1, 0>, 0.25 pigment { rgb <0.1, 0.7, 0.2> } }
  cylinder { <0, 0, -1>, <0, 0, 1>, 0.25 pigment { rgb <0.15, 0.3, 0.9> } }
  sphere { 0, 0.4 pigment { rgb 0.95 } }
  finish { phong 0.5 }
  rotate <30, 40, 0>
  translate <1.6, 1.2, 0>
}
