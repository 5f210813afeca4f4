// lights.pov -- light source kinds: point with fade, parallel, shadowless.
// Demonstrates: a warm point light with fade_distance/fade_power (the floor is
// brighter close to it, light falls off with distance: 2/(1+(d/fd)^fp)), a cool
// parallel light (sun-like: parallel shadows, no falloff) and a weak shadowless
// fill light (brightens everything but casts no shadow and adds no highlight).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -8> look_at <0, 0.5, 0> angle 55 }
background { rgb <0.1, 0.1, 0.15> }

light_source { <-2.5, 1.5, -0.5> rgb <1.0, 0.8, 0.5> fade_distance 1.5 fade_power 2 }
light_source { <10, 10, 5> rgb <0.45, 0.55, 0.85> parallel point_at <0, 0, 0> }
light_source { <0, 5, -10> rgb 0.15 shadowless }

plane { y, 0 pigment { rgb 0.85 } }

// a small marker where the faded point light is (emission: it glows, casts no shadow on itself)
sphere { <-2.5, 1.5, -0.5>, 0.08 pigment { rgbt <1, 0.9, 0.6, 0.6> } finish { emission 1 ambient 0 diffuse 0 } }
#for (I, 0, 4)
  cylinder { <-3 + 1.5 * I, 0, 1.5>, <-3 + 1.5 * I, 1.2, 1.5>, 0.2 pigment { rgb 0.9 } finish { phong 0.5 } }
#end
sphere { <1.2, 0.6, -1>, 0.6 pigment { rgb <0.8, 0.3, 0.3> } finish { phong 0.6 } }
