// patterns_tiling.pov -- the tiling pattern: all 27 tilings of POV-Ray 3.7 side by side (each
// turned from the x-z plane to face the camera), then tiling as a normal, in a texture_map and
// under a turbulence warp. Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2.5013, 2.0021, -10> look_at <2.5013, 2.0021, 0> right x*6.4 up y*4.8 }
background { rgb 0.2 }
light_source { <-5, 10, -20> rgb 1 }
#declare Map = color_map { [0 rgb <1, 0.25, 0.05>] [0.5 rgb <0.1, 0.8, 0.3>] [1 rgb <0.05, 0.2, 1>] }
#declare F = finish { ambient 0.5 diffuse 0.6 }
#macro Cell(N, T)
  box { <-0.47, -0.47, 0>, <0.47, 0.47, 0.1>
    texture { T }
    translate <mod(N - 1, 6), 4 - div(N - 1, 6), 0> }
#end
#declare I = 1;
#while (I <= 27)
  Cell(I, texture { pigment { tiling I color_map { Map } scale 0.18 rotate -90*x } finish { F } })
  #declare I = I + 1;
#end
Cell(28, texture { pigment { rgb 0.8 } finish { F } normal { tiling 7, 1.5 scale 0.2 rotate -90*x } })
Cell(29, texture { tiling 3 texture_map { [0.3 pigment { rgb <1, 1, 0> } finish { F }]
                   [0.7 pigment { rgb <0.5, 0, 0.5> } finish { F }] }
                   scale 0.25 rotate -90*x })
Cell(30, texture { pigment { tiling 2 color_map { Map } warp { turbulence 0.3 } scale 0.15 rotate -90*x } finish { F } })
