// old_finish_glass.pov -- glass written in POV-Ray 3.0 style: ior and refraction in finish{}.
// Demonstrates: POV-Ray 3.7 moves `ior` (and `caustics`) from the finish to the object's
// interior, and `refraction` scales the light through the surface (refraction 0.5: half at
// each surface, a quarter through a ball); an `ior` in the finish overrides interior{ior};
// a merge's children share its interior. povtrace warns about the old syntax as POV-Ray does.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera { location <0, 2.2, -7> look_at <0, 0.9, 0> angle 45 }
light_source { <-5, 9, -6> rgb 1 }
plane { y, 0 pigment { checker rgb <0.9, 0.85, 0.7>, rgb <0.2, 0.3, 0.5> } }
plane { z, 4 pigment { checker rgb <0.9, 0.3, 0.2>, rgb 0.95 scale 0.5 } }

#declare Old_Glass = finish { ambient 0 diffuse 0 specular 1 roughness 0.001 reflection 0.05 ior 1.5 refraction 1 }

sphere { <-2.3, 0.9, 0>, 0.9 pigment { rgbf <1, 1, 1, 0.95> } finish { Old_Glass } }
sphere { <0, 0.9, 0>, 0.9 pigment { rgbf <0.8, 1, 0.85, 0.95> }
         finish { Old_Glass refraction 0.5 } }
sphere { <2.3, 0.9, 0>, 0.9 pigment { rgbf 1 } finish { Old_Glass ior 1.2 } interior { ior 2 } }
merge {
  sphere { <-0.6, 0.35, -2>, 0.35 }
  sphere { <0.6, 0.35, -2>, 0.35 }
  cylinder { <-0.6, 0.35, -2>, <0.6, 0.35, -2>, 0.2 }
  pigment { rgbf <1, 0.9, 0.7, 0.9> }
  finish { ambient 0 diffuse 0.1 ior 1.33 }
}
