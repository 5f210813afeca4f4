// image_function.pov -- images computed from functions (image_map { function W, H { ... } }):
// a float function as a grey image_map, a pigment function as a colour image_map with
// transmit, a bump_map and an image_pattern from functions, and a material_map from one.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0.9, 0> angle 45 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-4, 8, -10> rgb 1 }
plane { y, 0 pigment { checker rgb 0.8, rgb 0.5 } }
#declare Rings = function { 0.5 + 0.5 * sin(12 * sqrt((x - 0.5) * (x - 0.5) + (y - 0.3) * (y - 0.3))) }
#macro Panel(X, Y, T)
  box { <0, 0, 0>, <1, 1, 0.1> texture { T } scale 1.4 translate <X, Y, 0> }
#end
Panel(-2.4, 1.7, texture { pigment { image_map { function 40, 30 { Rings(x, y, z) } interpolate 2 } } })
Panel(-0.7, 1.7, texture { pigment { image_map { function 24, 24 {
    pigment { gradient x color_map { [0 rgb <1, 0.2, 0> transmit 0] [1 rgb <0, 0.3, 1> transmit 0.8] } } } } } })
Panel( 1.0, 1.7, texture { pigment { rgb 0.8 } normal { bump_map { function 32, 32 { Rings(x, y, z) } } bump_size 2 } })
Panel(-2.4, 0.1, texture { pigment { image_pattern { function 16, 16 { x * y } } color_map { [0 rgb <0, 0, 0.3>] [1 rgb <1, 1, 0>] } } })
Panel(-0.7, 0.1, texture { material_map { function 8, 8 { (x > 0.5) * 0.004 + (y > 0.5) * 0.008 }
    texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgb <0, 1, 0> } } texture { pigment { rgb <0, 0, 1> } } } })
Panel( 1.0, 0.1, texture { pigment { image_map { function 20, 10 { x } map_type 0 once } } })
