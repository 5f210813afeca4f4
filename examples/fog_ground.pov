// fog_ground.pov -- ground fog (fog_type 2) with turbulence, lying in a valley.
// Demonstrates: fog_offset, fog_alt, a tilted up vector (rotate), turbulence with octaves,
// omega, lambda and turb_depth, and a second, constant fog far away.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -10> look_at <0, 1, 0> angle 60 }
background { rgb <0.4, 0.55, 0.85> }
light_source { <-10, 20, -10> rgb 1 }

fog {
  fog_type 2
  distance 4
  color rgb <0.85, 0.85, 0.9>
  fog_offset 0.4
  fog_alt 0.6
  turbulence <0.4, 0.3, 0.4>
  octaves 4 omega 0.6 lambda 2.2
  turb_depth 0.4
  up <0, 1, 0>
  rotate <0, 0, 5>
}
fog { distance 200 color rgb <0.7, 0.7, 0.8> }

plane { y, 0 pigment { checker rgb <0.3, 0.6, 0.3>, rgb <0.2, 0.4, 0.2> scale 2 } }
#for (i, 0, 5)
  cylinder { <-6 + i * 2.4, 0, i * 3>, <-6 + i * 2.4, 2.5, i * 3>, 0.3 pigment { rgb <0.6, 0.4, 0.2> } }
  sphere { <-6 + i * 2.4, 2.8, i * 3>, 0.8 pigment { rgb <0.2, 0.6, 0.25> } }
#end
