// texture_map_layered.pov -- texture_map entries that are layered textures and patterned
// textures (POV-Ray layers only plain textures; a map may hold both kinds).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> rgb 1 }
#declare Layered = texture { pigment { rgb <0.8, 0.3, 0.2> } } texture { pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <0, 0, 1, 0.3>] [1 rgbt 1] } scale 0.3 } finish { phong 0.5 } }
#declare Inner = texture { checker texture { pigment { rgb 1 } } texture { pigment { rgb <0.1, 0.5, 0.1> } } scale 0.25 }
plane { y, 0 texture { bozo texture_map { [0.4 Layered] [0.6 Inner] } scale 0.8 } }
sphere { <0, 1, 0>, 1 texture { gradient y texture_map { [0 Inner] [1 Layered] } } }
