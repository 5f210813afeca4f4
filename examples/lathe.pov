// lathe.pov -- lathes.
// Demonstrates: lathe { linear_spline, quadratic_spline, cubic_spline, bezier_spline } (an
// open profile whose bottom is not a surface, as POV-Ray draws it), and a lathe cut out of a
// glass cylinder.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 3.2, -7.5> look_at <0, 1, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

lathe { linear_spline 6, <0, 0>, <0.8, 0>, <0.8, 0.3>, <0.4, 0.6>, <0.5, 1.4>, <0, 1.4>
  translate <-2.4, 0, 1> pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.5 } }
lathe { quadratic_spline 5, <0, 0>, <0.3, 0>, <0.7, 1>, <0.2, 2>, <0, 2.2>
  translate <-0.9, 0, 1.2> pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.5 } }
lathe { cubic_spline 7, <0, 0>, <0.01, 0>, <0.8, 0.5>, <0.4, 1.5>, <0.8, 2.2>, <0, 2.2>, <0, 2>
  translate <0.6, 0, 1.4> pigment { rgb <0.3, 0.4, 0.9> } finish { phong 0.5 } }
lathe { bezier_spline 8, <0, 0>, <0.9, 0>, <1.2, 0.8>, <0.8, 1.4>, <0.8, 1.4>, <0.5, 1.8>, <0.3, 1.8>, <0, 1.6>
  translate <2.3, 0, 1.2> pigment { rgb <0.9, 0.9, 0.3> } finish { phong 0.5 } }

difference {
  cylinder { <0, 0.01, 0>, <0, 1.3, 0>, 0.8 }
  lathe { cubic_spline 6, <0, -0.2>, <0, 0.3>, <0.5, 0.5>, <0.3, 1>, <0, 1.5>, <0, 2> translate <0, 0, -0.5> }
  translate <0, 0, -1.6>
  pigment { rgbf <0.9, 1, 0.95, 0.9> } finish { phong 0.8 reflection 0.05 } interior { ior 1.4 }
}
