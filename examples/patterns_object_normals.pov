// patterns_object_normals.pov -- the object pattern (pigment, texture, normal), the facets
// normal (on the normal and with coords) and the average normal.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -8> look_at <0, 0.6, 0> angle 46 }
background { rgb <0.15, 0.2, 0.3> }
light_source { <-6, 9, -7> rgb 1 }
light_source { <7, 5, -4> rgb 0.35 }
#declare Star = union {
  box { <-0.5, -1, -2>, <0.5, 1, 2> }
  box { <-2, -1, -0.5>, <2, 1, 0.5> rotate 45*y }
}
plane { y, 0
  pigment { object { Star scale 1.2 rgb <0.8, 0.75, 0.6>, rgb <0.6, 0.1, 0.1> } translate <0, 0, 2> }
}
sphere { <-2.6, 1, 0>, 1
  texture { object { sphere { <0.4, 0.6, -0.5>, 0.8 }
    texture { pigment { rgb <0.2, 0.4, 0.8> } finish { phong 0.5 } },
    texture { pigment { rgb <0.9, 0.8, 0.2> } normal { bumps 0.6 scale 0.1 } } }
    translate <-2.6, 1, 0> }
}
sphere { <0, 1, 0>, 1
  pigment { rgb <0.7, 0.7, 0.75> }
  normal { facets size 0.15 }
  finish { specular 0.6 roughness 0.02 }
}
sphere { <2.6, 1, 0>, 1
  pigment { rgb <0.6, 0.8, 0.6> }
  normal { facets coords 0.6 size 0.3 }
  finish { specular 0.4 }
}
sphere { <-1.3, 0.6, -2.4>, 0.6
  pigment { rgb <0.9, 0.6, 0.4> }
  normal { average normal_map { [1 gradient x 2 scale 0.2] [2 bumps 0.8 scale 0.15] [1 wrinkles 1 scale 0.3] } }
}
sphere { <1.3, 0.6, -2.4>, 0.6
  pigment { rgb <0.5, 0.6, 0.9> }
  normal { object { sphere { <1.3, 1.2, -2.4>, 0.5 } normal { dents 1 scale 0.1 }, normal { ripples 0.8 scale 0.1 } } }
}
