// patterns_fractal.pov -- the fractal patterns: mandel (exponents 2, 3 and 5, exterior and
// interior types), julia, magnet (mandel and julia forms), a mandel normal, and
// pigment_pattern, slope and aoi. Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 50 }
background { rgb <0.2, 0.2, 0.25> }
light_source { <-5, 8, -10> rgb 1 }
#declare Map = color_map { [0 rgb <0.05, 0.05, 0.3>] [0.3 rgb <0.2, 0.7, 1>] [0.6 rgb <1, 0.9, 0.3>] [1 rgb <0.6, 0.1, 0.1>] }
#macro Tile(X, Y, P) box { <-1, -1, 0>, <1, 1, 0.2> pigment { P } translate <X, Y, 0> } #end
Tile(-3.3, 2.2, pigment { mandel 40 color_map { Map } scale 0.9 translate <-0.4, 0, 0> })
Tile(-1.1, 2.2, pigment { mandel 30 exponent 3 exterior 6, 0.3 interior 1, 1 color_map { Map } })
Tile( 1.1, 2.2, pigment { mandel 25 exponent 5 exterior 7, 4 color_map { Map } })
Tile( 3.3, 2.2, pigment { julia <0.353, 0.288>, 50 interior 5, 2 color_map { Map } scale 0.8 })
Tile(-3.3, 0, pigment { julia <-0.75, 0.11>, 40 exponent 4 exterior 2, 0.5 color_map { Map } scale 0.8 })
Tile(-1.1, 0, pigment { magnet 1 mandel 30 color_map { Map } scale 0.5 translate <0.8, 0, 0> })
Tile( 1.1, 0, pigment { magnet 2 julia <1.2, 0.3>, 30 exterior 8, 3 color_map { Map } scale 0.7 })
Tile( 3.3, 0, pigment { magnet 1 julia <0.6, 1.1>, 40 interior 6, 0.5 color_map { Map } })
box { <-1, -1, 0>, <1, 1, 0.2> translate <-3.3, -2.2, 0>
  pigment { rgb <0.9, 0.8, 0.6> } normal { mandel 30 1.5 scale 0.9 translate <-2.9, -2.2, 0> } }
Tile(-1.1, -2.2, pigment { pigment_pattern { checker rgb 1, rgb 0.3 scale 0.5 } color_map { Map } })
sphere { <1.1, -2.2, 0>, 1 pigment { slope y color_map { Map } } }
sphere { <3.3, -2.2, 0>, 1 pigment { aoi color_map { Map } } }
