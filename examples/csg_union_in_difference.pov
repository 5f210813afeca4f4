// csg_union_in_difference.pov -- a union nested inside other CSG operators.
// Demonstrates: POV-Ray's union keeps every child's surfaces, also inside a difference or an
// intersection, so in glass the surfaces of one child inside another show (each reads as
// leaving and re-entering the shared interior). Left: a cross of two glass cylinders with a
// spherical bite taken out (difference). Right: two overlapping glass spheres cut by a box
// (intersection). Compare csg_merge.pov, where merge removes such inner surfaces.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera { location <0.4, 1.6, -5> look_at <0, 0.1, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-4, 8, -6> rgb 1 }
plane { y, -1.2 pigment { checker rgb 0.95, rgb <0.25, 0.35, 0.65> scale 0.5 } }

#declare Glass = texture {
  pigment { rgbf <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.5 phong_size 80 }
}

difference {
  union {
    cylinder { <-1, 0, 0>, <1, 0, 0>, 0.3 }
    cylinder { <0, -1, 0>, <0, 1, 0>, 0.3 }
  }
  sphere { <0, 0, -1>, 0.5 }
  texture { Glass }
  interior { ior 1.5 }
  translate <-1.1, 0, 0>
}

intersection {
  union {
    sphere { <-0.3, 0, 0>, 0.7 }
    sphere { <0.3, 0, 0>, 0.7 }
  }
  box { <-0.8, -0.5, -0.5>, <0.8, 0.5, 0.5> }
  texture { Glass pigment { rgbf <1, 0.9, 0.8, 0.9> } }
  interior { ior 1.5 }
  rotate y * -25
  translate <1.1, 0, 0>
}
