// glass.pov -- benchmark: refraction and total internal reflection.
// Glass spheres, a thick glass slab seen at a grazing angle (TIR inside it), a glass
// prism and a hollow glass cylinder over a checker floor; max_trace_level 10.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 2.6, -7> look_at <0, 0.9, 0> angle 52 }
background { rgb <0.55, 0.65, 0.8> }
light_source { <-6, 10, -8> rgb 1 }
light_source { <7, 6, -3> rgb 0.35 }
plane { y, 0 pigment { checker rgb 0.9, rgb <0.2, 0.25, 0.45> scale 0.5 } }
plane { z, 6 pigment { checker rgb <0.9, 0.5, 0.3>, rgb 0.95 scale 0.7 } }
#declare Glass = texture { pigment { rgbf <0.97, 0.99, 0.98, 0.95> }
  finish { ambient 0 diffuse 0.05 phong 0.8 phong_size 120 reflection { 0.05, 1 fresnel on } conserve_energy } }
sphere { <-2.2, 0.9, 0>, 0.9 texture { Glass } interior { ior 1.5 } }
sphere { <-0.4, 0.5, -1.6>, 0.5 texture { Glass } interior { ior 1.9 } }
// thick slab, tilted: rays entering its side faces are totally reflected inside
box { <-0.9, 0, -0.2>, <0.9, 1.6, 0.2> texture { Glass } interior { ior 1.5 } rotate y*-35 translate <0.6, 0.01, 0.6> }
// prism
intersection {
  plane { z, 0.5 } plane { -z, 0.5 }
  plane { <0, -1, 0>, 0 } plane { <0.866, 0.5, 0>, 0.6 } plane { <-0.866, 0.5, 0>, 0.6 }
  texture { Glass } interior { ior 1.6 }
  rotate y*20 translate <2.4, 0.01, -0.4>
}
// hollow cylinder (a tube): refraction through two walls
difference {
  cylinder { <0, 0.01, 0>, <0, 1.4, 0>, 0.55 }
  cylinder { <0, 0.2, 0>, <0, 1.5, 0>, 0.45 }
  texture { Glass } interior { ior 1.45 }
  translate <1.5, 0, 2.2>
}
sphere { <0.2, 0.35, 2.8>, 0.35 pigment { rgb <0.9, 0.2, 0.15> } finish { phong 0.4 } }
