// spotlight.pov -- spotlights: radius, falloff and tightness.
// Demonstrates: three coloured spotlights on a floor and a wall, in an otherwise
// dark scene (ambient_light 0.2): left a hard-edged cone (radius = falloff - 1),
// middle a wide soft edge (radius 8, falloff 25), right a tight beam (tightness 30)
// with no sharp edge at all. Their overlaps add up.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light 0.2 }

camera { location <0, 3, -8> look_at <0, 1, 0> angle 55 }
background { rgb 0 }

plane { y, 0 pigment { rgb 0.9 } }
plane { z, 3 pigment { rgb 0.8 } }

light_source { <-3, 6, -3> rgb <1.0, 0.3, 0.3>
  spotlight point_at <-2.5, 0, 1> radius 14 falloff 15 }
light_source { <0, 6, -3> rgb <0.3, 1.0, 0.3>
  spotlight point_at <0, 0, 1.5> radius 8 falloff 25 }
light_source { <3, 6, -3> rgb <0.4, 0.4, 1.2>
  spotlight point_at <2.5, 0.5, 2> radius 20 falloff 40 tightness 30 }

sphere { <0, 0.6, 0.5>, 0.6 pigment { rgb 1 } finish { phong 0.5 } }
cylinder { <-2.2, 0, 1.5>, <-2.2, 1.5, 1.5>, 0.25 pigment { rgb 1 } }
