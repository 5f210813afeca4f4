// rainbow.pov -- a primary rainbow and a faint secondary arc, with an arc falloff.
// Demonstrates: rainbow angle, width, distance, direction, up, arc_angle, falloff_angle
// and a color_map with filter and transmit; two rainbows are averaged where both show.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1, -10> look_at <0, 6, 20> angle 90 }
background { rgb <0.35, 0.4, 0.5> }
light_source { <0, 30, -60> rgb 1 }
plane { y, 0 pigment { checker rgb 0.5, rgb 0.3 scale 3 } }

#declare Bow = color_map {
  [0.000 rgbft <1.0, 0.5, 1.0, 1.0, 1.0>]
  [0.100 rgbft <1.0, 0.5, 1.0, 0.8, 0.5>]
  [0.214 rgbft <0.5, 0.5, 1.0, 0.8, 0.5>]
  [0.328 rgbft <0.2, 0.2, 1.0, 0.8, 0.5>]
  [0.442 rgbft <0.2, 1.0, 1.0, 0.8, 0.5>]
  [0.556 rgbft <0.2, 1.0, 0.2, 0.8, 0.5>]
  [0.670 rgbft <1.0, 1.0, 0.2, 0.8, 0.5>]
  [0.784 rgbft <1.0, 0.5, 0.2, 0.8, 0.5>]
  [0.900 rgbft <1.0, 0.2, 0.2, 0.8, 0.5>]
  [1.000 rgbft <1.0, 0.2, 0.2, 1.0, 1.0>]
}
rainbow {
  angle 42.5 width 5 distance 1e3
  direction <0, -0.3, 1> up <0, 1, 0>
  arc_angle 120 falloff_angle 60
  color_map { Bow }
}
rainbow {
  angle 51 width 3 distance 1e3
  direction <0, -0.3, 1>
  arc_angle 150
  color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 0.9, 0.6, 0.7>] [1 rgbt <1, 1, 1, 1>] }
}
