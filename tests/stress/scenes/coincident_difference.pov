// Item 5a: a box minus a box that shares its front face (z = -1). POV-Ray leaves a
// noisy skin of the red front face over the hole; the rule (spans.hpp) removes the face.
#version 3.7;
#include "flat.inc"
camera { location <0.6, 0.8, -4> look_at <0, 0, 0> angle 40 }
difference {
  box { <-1, -1, -1>, <1, 1, 1> Flat(rgb <1, 0, 0>) }
  box { <-0.5, -0.5, -1>, <0.5, 0.5, 0> Flat(rgb <0, 1, 0>) scale 1/3 rotate <0, 0, 1e-13> scale 3 }
  rotate <17, 23, 5>
  translate <0.1, 0.2, 0.3>
}
