// Item 7b: objects 1e5 units from the origin (each axis), seen from 6 units away.
#version 3.7;
#include "flat.inc"
#declare P = <1e5, 1e5, 1e5>;
camera { location P + <0, 1.5, -6> look_at P angle 50 }
sphere { P + <-1.6, 0, 0>, 0.8 Flat(rgb <1, 0, 0>) }
box { P + <-0.5, -0.5, -0.5>, P + <0.5, 0.5, 0.5> Flat(rgb <0, 1, 0>) rotate <0, 0, 0> }
torus { 0.7, 0.2 rotate <-60, 0, 0> translate P + <1.7, 0, 0> Flat(rgb <0, 0, 1>) }
difference {
  cylinder { <0, -0.5, 0>, <0, 0.5, 0>, 0.6 Flat(rgb <1, 1, 0>) }
  sphere { <0, 0.5, 0>, 0.5 Flat(rgb <1, 0, 1>) }
  translate P + <0, -1.6, 1>
}
