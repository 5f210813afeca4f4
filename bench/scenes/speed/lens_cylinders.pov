// lens_cylinders.pov -- speed bench (issue 20): lenses cut from cylinders (intersections).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 1.6, -5> look_at <0, 0.8, 0> angle 50 }
background { rgb <0.5, 0.6, 0.8> }
light_source { <-4, 8, -6> rgb 1 }
plane { y, 0 pigment { checker rgb 1, rgb <0.8, 0.3, 0.2> scale 0.4 } }
plane { z, 3 pigment { checker rgb <0.9, 0.9, 0.5>, rgb <0.1, 0.4, 0.2> scale 0.5 } }
#declare Glass = material { texture { pigment { rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0.03 phong 0.7 phong_size 90 reflection { 0.03, 1 fresnel on } conserve_energy } }
  interior { ior 1.52 } }
// a cylindrical lens: the common part of two thick cylinders, capped by a third
intersection {
  cylinder { <0, -2, -1.3>, <0, 2, -1.3>, 1.5 }
  cylinder { <0, -2, 1.3>, <0, 2, 1.3>, 1.5 }
  cylinder { <0, -0.9, 0>, <0, 0.9, 0>, 2 }
  material { Glass } rotate y*15 translate <-1.3, 0.92, 0>
}
// a crossed lens: two perpendicular cylinder pairs
intersection {
  cylinder { <-2, 0, -1.1>, <2, 0, -1.1>, 1.25 }
  cylinder { <-2, 0, 1.1>, <2, 0, 1.1>, 1.25 }
  cylinder { <0, -2, -1.1>, <0, 2, -1.1>, 1.25 }
  cylinder { <0, -2, 1.1>, <0, 2, 1.1>, 1.25 }
  material { Glass } rotate <0, -25, 0> translate <1.3, 0.9, 0>
}
