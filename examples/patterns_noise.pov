// patterns_noise.pov -- the patterns built on POV-Ray's noise, one sphere each.
// Back row: bozo (default map), spotted, granite, agate, crackle.
// Front row: cells, wrinkles, dents, leopard, bozo with noise_generator 1 and 3.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -9> look_at <0, 0.4, 0.5> angle 50 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-6, 10, -8> rgb 1 }
plane { y, 0 pigment { rgb 0.6 } }
#declare Map = color_map { [0 rgb <0.1, 0.1, 0.3>] [0.5 rgb <0.9, 0.6, 0.2>] [1 rgb <1, 1, 0.9>] }
#macro Ball(X, Z, P) sphere { <X, 0.7, Z>, 0.7 pigment { P } } #end
Ball(-3.2, 1.8, pigment { bozo scale 0.3 })
Ball(-1.6, 1.8, pigment { spotted color_map { Map } scale 0.2 })
Ball( 0.0, 1.8, pigment { granite color_map { Map } scale 0.8 })
Ball( 1.6, 1.8, pigment { agate agate_turb 0.6 color_map { Map } scale 0.5 })
Ball( 3.2, 1.8, pigment { crackle color_map { Map } scale 0.3 })
Ball(-3.2, -0.6, pigment { cells color_map { Map } scale 0.25 })
Ball(-1.6, -0.6, pigment { wrinkles color_map { Map } scale 0.4 })
Ball( 0.0, -0.6, pigment { dents color_map { Map } scale 0.3 })
Ball( 1.6, -0.6, pigment { leopard color_map { Map } scale 0.08 })
sphere { <3.2, 0.7, -0.6>, 0.7 pigment { bozo noise_generator 1 color_map { Map } scale 0.25 }
  clipped_by { plane { x, 3.2 } } }
sphere { <3.2, 0.7, -0.6>, 0.7 pigment { bozo noise_generator 3 color_map { Map } scale 0.25 }
  clipped_by { plane { -x, -3.2 } } }
