// csg_merge.pov -- merge versus union on transparent objects.
// Demonstrates: the same three overlapping glass spheres built as a union (left)
// and as a merge (right). Through the union you see the inner surfaces where the
// spheres overlap; the merge removes every surface inside another child, so it is a
// single clean blob of glass.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera { location <0, 2.5, -7> look_at <0, 1.0, 0> angle 48 }
background { rgb <0.7, 0.75, 0.85> }
light_source { <-5, 10, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.95, rgb <0.2, 0.25, 0.5> scale 0.5 } }
plane { z, 4 pigment { gradient x color_map { [0 rgb <0.9, 0.4, 0.2>] [0.5 rgb <0.95, 0.9, 0.5>] [1 rgb <0.9, 0.4, 0.2>] } } }

#declare Blob = texture {
  pigment { rgbf <0.85, 0.95, 1.0, 0.9> }
  finish { ambient 0.05 diffuse 0.1 phong 0.5 phong_size 80 }
}

union {
  sphere { <-0.45, 0, 0>, 0.7 }
  sphere { < 0.45, 0, 0>, 0.7 }
  sphere { < 0, 0.65, 0>, 0.6 }
  texture { Blob }
  interior { ior 1.2 }
  translate <-1.7, 0.75, 0>
}
merge {
  sphere { <-0.45, 0, 0>, 0.7 }
  sphere { < 0.45, 0, 0>, 0.7 }
  sphere { < 0, 0.65, 0>, 0.6 }
  texture { Blob }
  interior { ior 1.2 }
  translate <1.7, 0.75, 0>
}
