// julia_fractal.pov -- quaternion and hypercomplex Julia sets.
// Demonstrates: julia_fractal { quaternion sqr and cube, hypercomplex sqr, max_iteration,
// precision, slice }, and one cut by a glass difference (refraction through its exact spans).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }

camera { location <0, 2.2, -6> look_at <0, 0.2, 0> angle 48 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-4, 8, -6> rgb 1 }
plane { y, -1.3 pigment { checker rgb 0.9, rgb 0.6 } }

julia_fractal {
  <-0.083, 0.0, -0.83, -0.025>
  quaternion sqr
  max_iteration 6
  precision 10
  pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.6 }
  scale 0.8 translate <-1.9, 0, 0>
}

julia_fractal {
  <-0.3, 0.5, 0.2, 0.1>
  quaternion cube
  max_iteration 5
  precision 10
  slice <0, 0, 0.3, 1>, 0.1
  pigment { rgb <0.3, 0.7, 0.4> }
  scale 0.8 translate <0, 0.2, 1.0>
}

difference {
  julia_fractal {
    <-0.2, 0.6, 0.2, 0.0>
    hypercomplex sqr
    max_iteration 5
    precision 10
  }
  box { <-2, -2, -2>, <2, 2, 0> rotate y*-30 }
  scale 0.8 translate <1.9, 0, 0>
  pigment { rgbf <0.9, 1, 0.95, 0.85> } finish { phong 0.8 } interior { ior 1.3 }
}
