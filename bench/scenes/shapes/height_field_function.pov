// Bench: a 512 x 512 height field from a pigment function.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -4> look_at <0, 0, 0> angle 50 }
light_source { <-5, 10, -8> rgb 1 }
background { rgb <0.6, 0.7, 0.85> }
height_field {
  function 512, 512 { pigment { bozo color_map { [0 rgb 0] [1 rgb 1] } scale 0.2 } }
  smooth
  pigment { rgb <0.4, 0.7, 0.3> }
  translate <-0.5, 0, -0.5> scale <4, 0.6, 4>
}
