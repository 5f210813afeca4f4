// normals.pov -- normal patterns: bumps, dents, wrinkles, ripples, waves (closed forms),
// quilted, granite and gradient with slope_map (numerical gradient, accuracy), a normal_map,
// a checker of normals, no_bump_scale and bump_size. Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -9> look_at <0, 0.4, 0.5> angle 50 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-6, 10, -8> rgb 1 }
plane { y, 0 pigment { rgb 0.7 } normal { ripples 0.6 frequency 3 } }
#macro Ball(X, Z, N) sphere { <X, 0.7, Z>, 0.7 pigment { rgb <0.9, 0.6, 0.3> } finish { phong 0.6 } normal { N } } #end
Ball(-3.2, 1.8, normal { bumps 0.8 scale 0.15 })
Ball(-1.6, 1.8, normal { dents 2 scale 0.3 })
Ball( 0.0, 1.8, normal { wrinkles 1 scale 0.3 })
Ball( 1.6, 1.8, normal { waves 0.8 frequency 4 scale 0.6 })
Ball( 3.2, 1.8, normal { quilted 0.8 control0 0.5 scale 0.3 })
Ball(-3.2, -0.6, normal { granite 0.5 scale 0.6 accuracy 0.01 })
Ball(-1.6, -0.6, normal { gradient y 2 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.2 })
Ball( 0.0, -0.6, normal { bozo normal_map { [0.3 bumps 1 scale 0.1] [0.7 dents 3 scale 0.2] } scale 0.5 })
Ball( 1.6, -0.6, normal { checker normal { bumps 1 scale 0.05 } normal { wrinkles 1 scale 0.2 } scale 0.4 })
Ball( 3.2, -0.6, normal { bumps bump_size 0.5 scale 0.3 no_bump_scale })
