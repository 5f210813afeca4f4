// media_absorbing_glass.pov -- interior media: absorption inside refracting glass.
// Demonstrates: a glass box (ior 1.5, hollow) whose interior absorbs red least, so thick
// paths through it turn cyan-dark; a second glass sphere nested inside it carries its
// own absorbing medium as well, so the box's medium goes on through the sphere (nested
// interiors); a merge of two overlapping boxes at the right holds one medium, counted once
// where they overlap.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.6, 0> angle 45 }
light_source { <-4, 8, -6> rgb 1 }
background { rgb <0.6, 0.7, 0.9> }

plane { y, -0.01 pigment { checker rgb 0.9, rgb 0.25 scale 0.5 } }

#declare Glass = texture { pigment { rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 phong 0.6 reflection 0.04 } }

box { <-2.4, 0, -1>, <0.2, 1.6, 1>
  texture { Glass }
  interior { ior 1.5 media { absorption <0.15, 0.6, 0.9> } }
  hollow
}
sphere { <-1.1, 0.8, 0>, 0.6
  texture { Glass }
  interior { ior 1.2 media { absorption <0.9, 0.2, 0.9> } }
  hollow
}
merge {
  box { <0.8, 0, -0.6>, <1.8, 1.2, 0.6> }
  box { <1.4, 0.3, -0.3>, <2.4, 0.9, 0.3> }
  texture { pigment { rgbt 1 } finish { ambient 0 diffuse 0 } }
  interior { media { absorption <1.2, 0.5, 0.1> } }
  hollow
}
