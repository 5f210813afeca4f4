// patterns_turbulence.pov -- marble, wood, spirals and gradient with turbulence, octaves,
// omega and lambda; onion and radial. Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -9> look_at <0, 0.4, 0.5> angle 50 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-6, 10, -8> rgb 1 }
plane { y, 0 pigment { gradient x turbulence 0.4 octaves 3 color_map { [0 rgb 0.3] [1 rgb 0.8] } } }
#declare Map = color_map { [0 rgb <0.9, 0.85, 0.7>] [0.3 rgb <0.6, 0.3, 0.1>] [0.7 rgb <0.3, 0.1, 0.05>] [1 rgb <0.9, 0.85, 0.7>] }
#macro Ball(X, Z, P) sphere { <X, 0.7, Z>, 0.7 pigment { P } } #end
Ball(-3.2, 1.8, pigment { marble scale 0.5 })
Ball(-1.6, 1.8, pigment { marble turbulence 1.5 color_map { Map } scale 0.6 })
Ball( 0.0, 1.8, pigment { wood })
Ball( 1.6, 1.8, pigment { wood turbulence 0.08 octaves 4 color_map { Map } scale 0.15 rotate <80, 20, 0> })
Ball( 3.2, 1.8, pigment { spiral1 3 turbulence 0.3 color_map { Map } scale 0.5 })
Ball(-3.2, -0.6, pigment { spiral2 5 color_map { Map } scale 0.4 })
Ball(-1.6, -0.6, pigment { gradient y turbulence 0.6 omega 0.7 lambda 3 color_map { Map } scale 0.5 })
Ball( 0.0, -0.6, pigment { onion turbulence 0.2 color_map { Map } scale 0.3 })
Ball( 1.6, -0.6, pigment { radial frequency 6 })
Ball( 3.2, -0.6, pigment { agate color_map { Map } })
