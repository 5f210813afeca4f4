camera {
  mesh_camera { 1 0 }
}
