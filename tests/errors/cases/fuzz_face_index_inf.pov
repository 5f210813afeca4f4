#version 3.7;
// libFuzzer: an infinite face index (1/0 warns and gives inf) was converted to int (UB).
mesh2 {
  vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }
  face_indices { 1, <0, 1, 1/0> }
}
