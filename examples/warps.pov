// warps.pov -- warp{} of every kind and their order with transforms: repeat (offset, flip),
// black_hole (falloff, strength, inverse), turbulence (octaves, omega, lambda), cylindrical,
// spherical, toroidal and planar mappings. Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -9> look_at <0, 0.4, 0.5> angle 50 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-6, 10, -8> rgb 1 }
#declare Map = color_map { [0 rgb <0.1, 0.2, 0.5>] [0.5 rgb <1, 0.9, 0.6>] [1 rgb <0.6, 0.1, 0.1>] }
plane { y, 0 pigment { gradient x color_map { Map } warp { repeat x*0.5 flip x offset z*0.2 } scale 2 } }
#macro Ball(X, Z, P) sphere { <X, 0.7, Z>, 0.7 pigment { P } } #end
Ball(-3.2, 1.8, pigment { checker rgb 1, rgb 0.2 scale 0.2 warp { black_hole <0, 0, -0.5>, 0.7 falloff 3 } translate <-3.2, 0.7, 1.8> })
Ball(-1.6, 1.8, pigment { checker rgb 1, rgb 0.2 scale 0.2 warp { black_hole <0, 0, -0.5>, 0.8 strength 1.5 inverse } translate <-1.6, 0.7, 1.8> })
Ball( 0.0, 1.8, pigment { gradient y color_map { Map } warp { turbulence 0.4 octaves 3 omega 0.6 lambda 2.5 } scale 0.5 })
Ball( 1.6, 1.8, pigment { checker rgb 1, rgb 0.2 scale 0.15 warp { cylindrical orientation y dist_exp 0.5 } translate <1.6, 0, 1.8> })
Ball( 3.2, 1.8, pigment { checker rgb 1, rgb 0.2 scale <0.1, 0.1, 0.5> warp { spherical orientation y } translate <3.2, 0.7, 1.8> })
Ball(-3.2, -0.6, pigment { checker rgb 1, rgb 0.2 scale 0.1 warp { toroidal major_radius 0.4 orientation y } translate <-3.2, 0.7, -0.6> })
Ball(-1.6, -0.6, pigment { bozo color_map { Map } scale 0.2 warp { planar } rotate 30*x })
Ball( 0.0, -0.6, pigment { gradient x color_map { Map } scale 0.3 warp { repeat y*0.4 offset x*0.1 } })
Ball( 1.6, -0.6, pigment { gradient x color_map { Map } warp { repeat x*0.3 } scale 0.5 rotate 45*z })
Ball( 3.2, -0.6, pigment { marble color_map { Map } turbulence 0.5 warp { turbulence 0.3 } scale 0.5 })
