// ovus.pov -- POV-Ray 3.7's ovus: an egg, a top-heavy one, and one cut by a glass difference.
// Demonstrates: ovus { bottom_radius, top_radius } for top < bottom and bottom < top < 2 bottom,
// its uv coordinates (uv_mapping), and refraction through its exact spans in a difference.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }

camera { location <0, 2.2, -6> look_at <0, 0.4, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-4, 8, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 0.9, rgb 0.6 } }

ovus { 1.0, 0.6
  pigment { uv_mapping checker rgb <0.9, 0.5, 0.2>, rgb <0.3, 0.2, 0.1> scale <0.1, 0.125, 1> }
  finish { phong 0.6 }
  scale 0.8 translate <-2, -0.2, 0.5>
}

ovus { 0.6, 1.0
  pigment { rgb <0.3, 0.7, 0.4> } finish { phong 0.5 }
  translate <0, -0.4, 1.2>
}

difference {
  ovus { 1.0, 0.7 }
  box { <-2, -0.2, -2>, <2, 3, 0> rotate y*-30 }
  pigment { rgbf <0.9, 1, 0.95, 0.8> } finish { phong 0.8 } interior { ior 1.35 }
  translate <2, -0.2, 0>
}
