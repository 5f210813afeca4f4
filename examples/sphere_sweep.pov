// sphere_sweep.pov -- the three sphere_sweep splines, alone and cut by a glass difference.
// Demonstrates: sphere_sweep { linear_spline, b_spline, cubic_spline, tolerance }, varying
// radii, and refraction through the exact spans of a sweep inside a CSG difference.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }

camera { location <0, 2.5, -7> look_at <0, 0.3, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-4, 8, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 0.9, rgb 0.6 } }

sphere_sweep {
  linear_spline 4,
  <-3.2, -0.6, 0>, 0.3, <-2.6, 0.8, 0.3>, 0.15, <-1.9, -0.2, -0.2>, 0.35, <-1.4, 1.0, 0>, 0.1
  tolerance 1e-4
  pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.6 }
}

sphere_sweep {
  b_spline 6,
  <-1.0, -0.8, 1>, 0.2, <-0.6, 1.2, 0.5>, 0.3, <0.0, -0.6, 0>, 0.25, <0.5, 1.3, 0.2>, 0.15,
  <1.0, -0.5, 0.6>, 0.3, <1.2, 1.0, 1.0>, 0.2
  pigment { rgb <0.3, 0.7, 0.4> } finish { phong 0.5 }
}

difference {
  sphere_sweep {
    cubic_spline 6,
    <1.2, -0.8, 0>, 0.3, <1.6, -0.5, -0.5>, 0.3, <2.4, 0.6, 0>, 0.45, <3.0, -0.3, 0.3>, 0.25,
    <2.6, 1.2, 0.2>, 0.35, <2.0, 1.5, 0>, 0.3
  }
  box { <1.0, -2, -2>, <4, 0.3, -0.1> }
  pigment { rgbf <0.9, 1, 0.95, 0.8> } finish { phong 0.8 } interior { ior 1.35 }
}
