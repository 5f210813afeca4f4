// mesh2.pov -- triangle meshes in mesh2 form.
// Demonstrates: mesh2 { vertex_vectors normal_vectors face_indices } : a
// smooth-shaded octahedron-based "gem" with per-vertex normals (smooth triangles,
// normals interpolated across faces), next to the same mesh without normals (flat
// facets), and a mesh2 height field (a grid built with #for loops into the arrays).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.2, -7> look_at <0, 0.9, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

// smooth: the six vertices of an octahedron, normals = positions (a sphere-like shading)
mesh2 {
  vertex_vectors { 6, <1,0,0>, <-1,0,0>, <0,1,0>, <0,-1,0>, <0,0,1>, <0,0,-1> }
  normal_vectors { 6, <1,0,0>, <-1,0,0>, <0,1,0>, <0,-1,0>, <0,0,1>, <0,0,-1> }
  face_indices { 8,
    <0,2,4>, <4,2,1>, <1,2,5>, <5,2,0>,
    <0,4,3>, <4,1,3>, <1,5,3>, <5,0,3> }
  pigment { rgb <0.9, 0.4, 0.2> }
  finish { phong 0.7 }
  rotate y*20
  translate <-2.2, 1.0, 0>
}
// flat: the same faces without normals
mesh2 {
  vertex_vectors { 6, <1,0,0>, <-1,0,0>, <0,1,0>, <0,-1,0>, <0,0,1>, <0,0,-1> }
  face_indices { 8,
    <0,2,4>, <4,2,1>, <1,2,5>, <5,2,0>,
    <0,4,3>, <4,1,3>, <1,5,3>, <5,0,3> }
  pigment { rgb <0.2, 0.6, 0.9> }
  finish { phong 0.7 }
  rotate y*20
  translate <0, 1.0, 0>
}

// a small height field: N x N grid, z = a sum of cosines
#declare N = 12;
mesh2 {
  vertex_vectors {
    N * N,
    #for (J, 0, N - 1)
      #for (I, 0, N - 1)
        #declare U = I / (N - 1) * 2 - 1;
        #declare V = J / (N - 1) * 2 - 1;
        <U, 0.25 * cos(3 * U) * cos(3 * V) + 0.25, V>,
      #end
    #end
  }
  face_indices {
    (N - 1) * (N - 1) * 2,
    #for (J, 0, N - 2)
      #for (I, 0, N - 2)
        <J * N + I, J * N + I + 1, (J + 1) * N + I>,
        <J * N + I + 1, (J + 1) * N + I + 1, (J + 1) * N + I>,
      #end
    #end
  }
  pigment { rgb <0.4, 0.8, 0.3> }
  finish { phong 0.3 }
  scale 1.1
  rotate y*-30
  translate <2.3, 0, 0>
}
