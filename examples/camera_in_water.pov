// Camera under water: the camera starts inside a box of water (ior 1.33, exponential fade),
// so every camera ray begins in that medium. The box's floor face lies exactly on the floor
// plane: a ray reaching the floor must hit the plane (an opaque surface it enters), not leave
// the water there and pass under the floor. Looking up, the water surface reflects totally
// beyond the critical angle (about 48.8 degrees from the normal).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 0.5, -3> look_at <0, 1.5, 2> }
light_source { <2, 10, -3> White }
box { <-10, -2, -10>, <10, 1, 10>
  pigment { rgbf <0.7, 0.9, 1, 0.9> }
  finish { reflection { 0.02, 1 fresnel } }
  interior { ior 1.33 fade_distance 8 fade_power 1001 fade_color <0.3, 0.7, 0.9> }
  hollow }
plane { y, -2 pigment { checker White SeaGreen } }
sphere { <0, 2.5, 3>, 1 pigment { Orange } finish { phong 0.5 } }
sphere { <-1.5, 0, 2>, 0.6 pigment { Yellow } }
plane { z, 12 pigment { SkyBlue } finish { ambient 1 diffuse 0 } }
