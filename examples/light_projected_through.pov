// light_projected_through.pov -- projected_through: a light cast only through an object.
// Demonstrates: the light reaches a point only if the ray from the point to the light
// crosses the projector object (a ring of boxes, not itself part of the scene); blockers
// count only between the point and the projector (the sphere casts its shadow); a fill
// (shadowless) light through a disc-shaped cylinder; the second light's projector moves
// with its light_source's translate.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light 0.2 }

camera { location <0, 5, -7> look_at <0, 0, 0> angle 50 }
background { rgb 0 }
plane { y, 0 pigment { rgb 0.9 } }
sphere { <0.4, 0.5, 0>, 0.5 pigment { rgb <1, 0.4, 0.3> } }

#declare Ring = union {
  #for (I, 0, 7)
    box { <-0.12, -0.02, 0.35>, <0.12, 0.02, 0.6> rotate I*45*y }
  #end
}
light_source { <0, 5, 0> rgb 1.5 projected_through { Ring translate 2.5*y } }
light_source { <0, 4, 0> rgb <0.3, 0.5, 1> shadowless
  projected_through { cylinder { <0, -0.01, 0>, <0, 0.01, 0>, 0.4 translate 2*y } }
  translate <-2.5, 0, 1>
}
