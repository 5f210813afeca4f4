// maps.pov -- blend maps: a colour_map with many entries, hard edges, filter and transmit; a
// pigment_map; a texture_map (finishes blended too); a checker of textures; the wave types,
// frequency and phase. Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -9> look_at <0, 0.4, 0.5> angle 50 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-6, 10, -8> rgb 1 }
plane { y, 0 texture { checker texture { pigment { rgb 0.8 } } texture { pigment { rgb 0.4 } finish { phong 1 } } } }
#declare Rainbow = color_map {
  [0.00 rgb <1, 0, 0>] [0.15 rgb <1, 0.5, 0>] [0.30 rgb <1, 1, 0>] [0.45 rgb <0, 1, 0>]
  [0.45 rgb <0, 0.6, 1>] [0.60 rgb <0, 0, 1>] [0.75 rgb <0.5, 0, 1>] [0.90 rgb <1, 0, 1>] [1.00 rgb <1, 0, 0>] }
#macro Ball(X, Z, T) sphere { <X, 0.7, Z>, 0.7 texture { T } } #end
Ball(-3.2, 1.8, texture { pigment { gradient y color_map { Rainbow } scale 0.5 } })
Ball(-1.6, 1.8, texture { pigment { gradient x color_map { [0.3 rgbf <1, 1, 1, 1>] [0.7 rgbt <1, 0.2, 0.1, 0.6>] } scale 0.4 } })
Ball( 0.0, 1.8, texture { pigment { bozo pigment_map { [0.3 checker rgb 1, rgb 0 scale 0.1] [0.7 granite scale 0.5] [0.9 rgb <0.2, 0.5, 1>] } scale 0.4 } })
Ball( 1.6, 1.8, texture { gradient y texture_map {
    [0.4 pigment { rgb <0.9, 0.2, 0.1> } finish { phong 1 }]
    [0.6 pigment { rgb <0.1, 0.3, 0.9> } normal { bumps 0.8 scale 0.05 }] } scale 0.7 translate 0.35*y })
Ball( 3.2, 1.8, texture { pigment { gradient y color_map { Rainbow } frequency 3 phase 0.2 scale 1.4 } })
Ball(-3.2, -0.6, texture { pigment { gradient x triangle_wave color_map { Rainbow } scale 0.5 } })
Ball(-1.6, -0.6, texture { pigment { gradient x sine_wave color_map { Rainbow } scale 0.5 } })
Ball( 0.0, -0.6, texture { pigment { gradient x scallop_wave color_map { Rainbow } scale 0.5 } })
Ball( 1.6, -0.6, texture { pigment { gradient x cubic_wave color_map { Rainbow } scale 0.5 } })
Ball( 3.2, -0.6, texture { pigment { gradient x poly_wave 3 color_map { Rainbow } scale 0.5 } })
