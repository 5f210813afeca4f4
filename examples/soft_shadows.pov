// soft_shadows.pov -- area light: umbra and penumbra.
// Demonstrates: an area_light (a 2 x 2 unit square sampled 5 x 5, adaptive 1,
// no jitter, so the result is deterministic): shadows are sharp where an object
// touches the floor and soften with distance from it (the tall post and the
// floating sphere show a wide penumbra).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.5, -7> look_at <0, 0.6, 0> angle 48 }
background { rgb <0.6, 0.7, 0.85> }

light_source { <-3, 7, -2> rgb 1
  area_light <2, 0, 0>, <0, 0, 2>, 5, 5
  adaptive 1
}

plane { y, 0 pigment { rgb <0.9, 0.88, 0.82> } }

sphere { <-1.2, 0.8, 0.5>, 0.8 pigment { rgb <0.85, 0.3, 0.2> } }
sphere { < 1.0, 1.6, -0.3>, 0.45 pigment { rgb <0.2, 0.6, 0.9> } }
box { <0.5, 0, 1.2>, <1.6, 0.6, 2.2> rotate y*25 pigment { rgb <0.3, 0.75, 0.3> } }
cylinder { <2.3, 0, 1.0>, <2.3, 2.5, 1.0>, 0.1 pigment { rgb 0.95 } }
