// uv_mapping.pov -- uv_mapping in pigments, normals, textures and objects on the shapes with
// uv coordinates (sphere, box, torus, sor, mesh2 uv_vectors) and on a plane (POV-Ray's
// default: world x and y). Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0.6, 0> angle 55 }
background { rgb <0.2, 0.25, 0.3> }
light_source { <-6, 9, -8> rgb 1 }
#declare Check = pigment { checker rgb <0.9, 0.2, 0.1>, rgb 0.95 scale <0.125, 0.1, 1> }
plane { y, -1 pigment { uv_mapping checker rgb 0.4, rgb 0.7 scale 0.5 } }
sphere { <-3, 0.6, 0>, 1.1 pigment { uv_mapping Check } rotate <0, 30, 20> }
box { <-1, -1, -1>, <1, 1, 1> pigment { uv_mapping gradient x color_map { [0 rgb <0, 0.3, 1>] [1 rgb <1, 1, 0>] } frequency 4 }
  rotate <20, -35, 0> translate <0, 0.6, 0> scale 0.8 }
torus { 1, 0.4 uv_mapping texture { pigment { checker rgb <0.1, 0.6, 0.2>, rgb 1 scale <0.05, 0.125, 1> } }
  rotate <-60, 0, 0> translate <3, 0.6, 0> }
sor { 5, <0, -0.5>, <0.6, 0>, <0.4, 0.7>, <0.7, 1.3>, <0, 1.6>
  pigment { uv_mapping checker rgb <0.3, 0.3, 0.9>, rgb 1 scale <0.1, 0.5, 1> }
  normal { uv_mapping gradient x 0.8 scale 0.1 } translate <-1.2, -1, -2.5> }
mesh2 {
  vertex_vectors { 4, <-1, 0, 0>, <1, 0, 0>, <1, 1.5, 0>, <-1, 1.5, 0> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_indices { 2, <0, 1, 2>, <0, 2, 3> }
  pigment { uv_mapping radial frequency 6 color_map { [0 rgb 1] [0.5 rgb 1] [0.5 rgb <0.8, 0.1, 0.5>] } translate <0.5, 0, 0.5> rotate 90*x }
  translate <1.5, -1, -2.5>
}
