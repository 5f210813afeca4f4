light_group {
  sphere { 0, 1 } pigment { rgb 1 }
}
