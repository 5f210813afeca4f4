// Item 5c: merge of two coincident spheres written differently (centre vs translate),
// and a union of the same pair as separate top-level objects.
#version 3.7;
#include "flat.inc"
camera { location <0, 0, -6> look_at <0, 0, 0> angle 50 }
merge {
  sphere { <0.1, 0.2, 0.3>, 1 Flat(rgb <1, 0, 0>) }
  sphere { <0, 0, 0>, 1 Flat(rgb <0, 1, 0>) translate <0.1, 0.2, 0.3> }
  rotate <10, 20, 30>
  translate <-1.2, 0, 0>
}
union {
  sphere { <0.1, 0.2, 0.3>, 1 Flat(rgb <1, 0, 0>) }
  sphere { <0, 0, 0>, 1 Flat(rgb <0, 0, 1>) translate <0.1, 0.2, 0.3> }
  rotate <10, 20, 30>
  translate <1.2, 0, 0>
}
