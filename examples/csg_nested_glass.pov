// csg_nested_glass.pov -- nested transparent CSG.
// Demonstrates: transparent CSG inside transparent CSG. A glass cube with a
// spherical cavity (difference) holds a coloured glass core made as a merge of
// three crossing cylinders (ior 1.3), and a glass lens (intersection of two spheres)
// stands beside it. Refraction through several interfaces, each handled by the
// ray's interior list.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera { location <0, 2.8, -7> look_at <0, 1.0, 0> angle 45 }
background { rgb <0.7, 0.75, 0.85> }
light_source { <-5, 10, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.95, rgb <0.6, 0.2, 0.2> } }

#declare ClearGlass = texture {
  pigment { rgbf <1, 1, 1, 0.97> }
  finish { ambient 0 diffuse 0.03 phong 0.6 phong_size 100 reflection { 0, 1 fresnel on } conserve_energy }
}

// glass cube with a spherical cavity, 0.01 above the floor (a face flush with the floor
// would be a coincident surface, decided by rounding noise)
difference {
  box { <-1, -1, -1>, <1, 1, 1> }
  sphere { 0, 0.85 }
  texture { ClearGlass }
  interior { ior 1.5 }
  rotate y*30
  translate <-1.3, 1.01, 0>
}
// inside the cavity: a green glass jack
merge {
  cylinder { <-0.7, 0, 0>, <0.7, 0, 0>, 0.2 }
  cylinder { <0, -0.7, 0>, <0, 0.7, 0>, 0.2 }
  cylinder { <0, 0, -0.7>, <0, 0, 0.7>, 0.2 }
  pigment { rgbf <0.3, 0.95, 0.4, 0.8> }
  finish { ambient 0.05 diffuse 0.1 phong 0.5 }
  interior { ior 1.3 }
  rotate <30, 40, 0>
  translate <-1.3, 1.01, 0>
}
// a lens
intersection {
  sphere { <0, 0, -1.2>, 1.6 }
  sphere { <0, 0,  1.2>, 1.6 }
  texture { ClearGlass }
  interior { ior 1.5 }
  rotate y*-20
  translate <1.6, 1.25, 0>
}
