// transparency.pov -- filter versus transmit, and interior fade.
// Demonstrates: a red filter panel (rgbf: light passing is tinted by the colour)
// next to a red transmit panel (rgbt: light passes unchanged, the red is added on
// top), and a half filter / half transmit panel (rgbft). Front: three glass blocks
// with interior fade (fade_distance, fade_power 2 and the exponential
// fade_power 1001) and fade_color: thicker glass is darker and more coloured.
// Shadows through the panels are tinted accordingly. Everything transparent floats
// 0.01 above the floor (no coincident surfaces).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 3, -7.5> look_at <0, 0.9, 0> angle 52 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-3, 9, -9> rgb 1 }
plane { y, 0 pigment { checker rgb 0.95, rgb <0.2, 0.2, 0.3> scale 0.5 } }
plane { z, 3 pigment { gradient x color_map { [0 rgb <0.2, 0.8, 0.3>] [0.5 rgb <0.95, 0.95, 0.95>] [1 rgb <0.2, 0.8, 0.3>] } scale 2 } }

box { <-3.0, 0.01, 0.5>, <-1.2, 1.8, 0.55> pigment { rgbf <1, 0.45, 0.45, 0.8> } }
box { <-0.9, 0.01, 0.5>, < 0.9, 1.8, 0.55> pigment { rgbt <1, 0.45, 0.45, 0.8> } }
box { < 1.2, 0.01, 0.5>, < 3.0, 1.8, 0.55> pigment { rgbft <1, 0.45, 0.45, 0.4, 0.4> } }

#declare Clear = finish { ambient 0 diffuse 0 phong 0.5 }
// a wedge-shaped block each: thickness grows to the right, so does the fade
#declare Wedge = intersection { box { <-0.6, 0.01, -0.5>, <0.6, 0.8, 0.5> } plane { <-0.6, 0, 1>, 0.25 } }
object { Wedge translate <-2.0, 0, -1.8> pigment { rgbf <1, 1, 1, 1> } finish { Clear }
  interior { ior 1.0 fade_distance 0.5 fade_power 2 fade_color <0.2, 0.4, 1.0> } }
object { Wedge translate < 0.0, 0, -1.8> pigment { rgbf <1, 1, 1, 1> } finish { Clear }
  interior { ior 1.0 fade_distance 0.5 fade_power 1001 fade_color <0.2, 0.4, 1.0> } }
object { Wedge translate < 2.0, 0, -1.8> pigment { rgbf <1, 1, 1, 1> } finish { Clear }
  interior { ior 1.45 fade_distance 1.0 fade_power 1001 fade_color <1.0, 0.5, 0.1> } }
