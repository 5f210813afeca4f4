// bicubic_patch.pov -- Bezier patches.
// Demonstrates: bicubic_patch { type 0 and 1, flatness, u_steps, v_steps, uv_vectors } with a
// uv_mapped checker, and a patch seen through a glass sphere (a surface in refraction).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }

camera { location <0, 4, -7> look_at <0, 0.3, 0> angle 45 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-4, 9, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 0.9, rgb 0.6 } }

#declare Wave = bicubic_patch {
  type 1 flatness 0.01 u_steps 4 v_steps 4
  <0, 0, 0>, <1, 1, 0>, <2, -1, 0>, <3, 0, 0>,
  <0, 1, 1>, <1, 2, 1>, <2, 0, 1>, <3, 1, 1>,
  <0, -1, 2>, <1, 0, 2>, <2, -2, 2>, <3, -1, 2>,
  <0, 0, 3>, <1, 1, 3>, <2, -1, 3>, <3, 0, 3>
}

object { Wave
  uv_mapping pigment { checker rgb <0.9, 0.4, 0.2>, rgb <0.2, 0.4, 0.8> scale 0.25 }
  finish { phong 0.6 }
  translate <-3.4, 0, -1>
}

bicubic_patch {
  type 0 u_steps 3 v_steps 2
  uv_vectors <0, 0>, <2, 0>, <2, 1>, <0, 1>
  <0, 0, 0>, <1, 0.5, 0>, <2, 0.5, 0>, <3, 0, 0>,
  <0, 0.5, 1>, <1, 2.5, 1>, <2, 2.5, 1>, <3, 0.5, 1>,
  <0, 0.5, 2>, <1, 2.5, 2>, <2, 2.5, 2>, <3, 0.5, 2>,
  <0, 0, 3>, <1, 0.5, 3>, <2, 0.5, 3>, <3, 0, 3>
  uv_mapping pigment { checker rgb 1, rgb <0.3, 0.6, 0.3> scale 0.25 }
  translate <0.4, -0.5, -1>
}

sphere { <1.5, 0.4, -1.6>, 0.7
  pigment { rgbf <0.95, 1, 0.95, 0.9> } finish { phong 0.8 } interior { ior 1.4 }
}
