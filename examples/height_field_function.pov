// height_field_function.pov -- height fields from functions.
// Demonstrates: height_field { function W, H { ... } } with a float function (including values
// outside 0..1, which POV-Ray wraps around 16 bits), with a pigment function (its grey), smooth
// and water_level, and one in a glass intersection.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }

camera { location <0, 3, -5> look_at <0, 0, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-4, 8, -6> rgb 1 }
plane { y, -0.5 pigment { checker rgb 0.9, rgb 0.6 } }

height_field {
  function 40, 40 { 0.5 + 0.45 * sin(x * 9) * cos(y * 7) }
  smooth
  pigment { rgb <0.9, 0.5, 0.2> }
  translate <-0.5, 0, -0.5> scale <1.6, 0.6, 1.6> translate <-1.4, -0.4, 0.6>
}

height_field {
  function 30, 30 { pigment { bozo color_map { [0 rgb 0] [1 rgb <1, 0.8, 0.6>] } scale 0.3 } }
  water_level 0.2
  pigment { rgb <0.3, 0.7, 0.4> }
  translate <-0.5, 0, -0.5> scale <1.6, 0.8, 1.6> translate <1.4, -0.4, 0.6>
}

intersection {
  height_field { function 25, 25 { x * 1.1 - 0.05 } translate <-0.5, 0, -0.5> }
  sphere { 0, 0.7 }
  pigment { rgbf <0.9, 1, 0.95, 0.8> } finish { phong 0.8 } interior { ior 1.35 }
  scale <1.5, 1, 1.5> translate <0, -0.1, -1.2>
}
