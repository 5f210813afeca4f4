// parametric: a rippled sheet (u, 0.3 sin 3u cos 2v, v) in a box container, with precompute,
// tilted towards the camera; the checker shows the surface's uv-independent object space.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at 0 angle 30 }
light_source { <-3, 5, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
parametric {
  function { u } function { 0.3 * sin(3 * u) * cos(2 * v) } function { v }
  <-0.8, -0.8>, <0.8, 0.8>
  contained_by { box { <-0.8, -0.4, -0.8>, <0.8, 0.4, 0.8> } }
  max_gradient 1.2
  accuracy 0.01
  precompute 10 x, y, z
  pigment { checker rgb <1, 0.6, 0.2> rgb 0.9 scale 0.2 }
  rotate -30*x
}
