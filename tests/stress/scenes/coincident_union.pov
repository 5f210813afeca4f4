// Item 5b: a union of boxes whose front faces coincide (z = -1 for x < 0.3) and that
// touch at x = 0.3. The rule: the first-written object wins a coincident surface.
#version 3.7;
#include "flat.inc"
camera { location <0.6, 0.8, -4> look_at <0, 0, 0> angle 40 }
union {
  box { <-1, -1, -1>, <1, 1, 1> Flat(rgb <1, 0, 0>) }
  box { <-1, -1, -1>, <0.3, 1, 1> Flat(rgb <0, 1, 0>) scale 1/3 rotate <0, 0, 1e-13> scale 3 }
  box { <0.3, -1, -1>, <1.2, 0.5, 1> Flat(rgb <0, 0, 1>) }
  rotate <17, 23, 5>
  translate <0.1, 0.2, 0.3>
}
