// function_pattern.pov -- the function pattern and functions of patterns and pigments.
// Demonstrates: pigment { function {...} color_map } with a user expression, a normal from a
// function, f_ridged_mf and f_granite-style pattern functions from functions.inc, a pigment
// function's .red/.green/.blue members re-mixed (the gamma-correction idiom of POV-Ray's
// sample scenes), select() and a texture_map driven by a function.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 55 }
background { rgb 0.1 }
light_source { <-4, 6, -8> rgb 1 }

#declare Rings = function { sin(sqrt(x * x + y * y) * 12) * 0.5 + 0.5 }
box { <-1, -1, 0>, <1, 1, 0.1> translate <-2.3, 1.1, 0>
  pigment { function { Rings(x, y, z) } color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb <1, 0.9, 0.4>] } } }

box { <-1, -1, 0>, <1, 1, 0.1> translate <0, 1.1, 0>
  pigment { function { f_ridged_mf(x * 2, y * 2, z, 0.7, 2, 4, 1, 2, 2) * 0.5 }
            color_map { [0 rgb 0] [1 rgb <0.9, 0.5, 0.2>] } } }

#declare Marb = function { pattern { marble turbulence 0.5 scale 0.5 } }
box { <-1, -1, 0>, <1, 1, 0.1> translate <2.3, 1.1, 0>
  pigment { function { select(Marb(x, y, z) - 0.5, Marb(x, y, z) * 2, 1 - Marb(x, y, z)) }
            color_map { [0 rgb <0.2, 0.1, 0>] [1 rgb <0.9, 0.9, 0.8>] } } }

#declare Src = function { pigment { gradient x color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } scale 2 translate -x } }
box { <-1, -1, 0>, <1, 1, 0.1> translate <-2.3, -1.1, 0>
  pigment { average pigment_map {
    [function { pow(Src(x, y, z).red, 2.2) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [function { pow(Src(x, y, z).green, 2.2) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [function { pow(Src(x, y, z).blue, 2.2) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }] } } }

box { <-1, -1, 0>, <1, 1, 0.1> translate <0, -1.1, 0>
  pigment { rgb 0.8 }
  normal { function { abs(sin(x * 8) * sin(y * 8)) } 0.6 } finish { phong 0.5 } }

box { <-1, -1, 0>, <1, 1, 0.1> translate <2.3, -1.1, 0>
  texture { function { f_noise3d(x * 3, y * 3, z * 3) }
    texture_map { [0.45 pigment { rgb <0.2, 0.5, 0.2> }] [0.55 pigment { rgb <0.9, 0.9, 0.7> } finish { phong 1 }] } } }
