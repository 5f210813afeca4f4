// antialiasing.pov -- jaggies and moire, to be rendered with anti-aliasing.
// Demonstrates: a black/white checker floor running to the horizon (moire far
// away), thin high-contrast cylinders and a tilted box with hard edges (stair-steps
// without AA). Render once with -A and once with +A0.3 +AM1 +R3 (the reference) to
// compare; adaptive method 1 only supersamples where neighbouring pixels differ.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J (compare with -A).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.5, -6> look_at <0, 0.8, 0> angle 55 }
background { rgb <0.95, 0.95, 1.0> }
light_source { <-4, 10, -6> rgb 1 shadowless }

plane { y, 0 pigment { checker rgb 1, rgb 0 } finish { ambient 0.3 diffuse 0.7 } }

// thin dark wires against the bright sky
#for (I, 0, 6)
  cylinder { <-3 + I, 0, 2>, <-2.3 + I, 3.5, 2>, 0.015 + 0.01*I pigment { rgb 0 } }
#end
// a slightly rotated box: near-horizontal and near-vertical edges
box { <-0.8, 0, -0.8>, <0.8, 1.6, 0.8> rotate <0, 20, 3> translate <-1.5, 0, 0>
  pigment { rgb <0.9, 0.1, 0.1> } finish { ambient 0.4 } }
sphere { <1.6, 0.7, -0.5>, 0.7 pigment { rgb <0.1, 0.2, 0.9> } finish { ambient 0.4 } }
