// prism.pov -- prisms.
// Demonstrates: prism { linear_spline with two outlines (a hole), an unclosed outline closed
// as POV-Ray closes it, quadratic_spline, cubic_spline with conic_sweep, bezier_spline },
// and a prism cut out of a glass box.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 4.5, -7> look_at <0, 0.4, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

prism { linear_sweep linear_spline 0, 0.8, 9,
  <-1, -0.8>, <1, -0.8>, <1, 0.8>, <-1, 0.8>, <-1, -0.8>, <-0.5, -0.4>, <0.5, -0.4>, <0, 0.4>, <-0.5, -0.4>
  translate <-2, 0, 1> pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.5 } }
prism { quadratic_spline 0, 0.6, 7, <0, -1>, <1, 0>, <0, 0.8>, <-1, 0>, <0, -1>, <1, 0>, <0, 0.8>
  scale 0.8 translate <0.2, 0, 1.6> pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.5 } }
prism { conic_sweep cubic_spline 0.4, 1, 7, <0, -1>, <1, 0>, <0, 1>, <-1, 0>, <0, -1>, <1, 0>, <0, 1>
  rotate 180 * x translate <2.2, 1, 1.2> pigment { rgb <0.3, 0.4, 0.9> } finish { phong 0.5 } }
prism { bezier_spline 0, 0.5, 8, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0, 1>, <-1, 1>, <-1, 0>, <0, 0>
  scale 0.8 translate <-1.6, 0, -1.4> pigment { rgb <0.9, 0.9, 0.3> } finish { phong 0.5 } }

difference {
  box { <-0.8, 0.01, -0.8>, <0.8, 1.2, 0.8> }
  prism { linear_spline -1, 2, 4, <-0.5, -0.3>, <0.5, -0.3>, <0, 0.5>, <-0.5, -0.3> rotate -90 * x translate <0, 0.6, 0> }
  translate <1, 0, -1.2>
  pigment { rgbf <0.9, 1, 0.95, 0.9> } finish { phong 0.8 reflection 0.05 } interior { ior 1.4 }
}
