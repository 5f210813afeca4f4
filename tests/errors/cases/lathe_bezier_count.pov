// Bezier lathe points come in fours
lathe {
  bezier_spline 6, <0,0>, <1,0>, <1,1>, <0,1>, <0,2>, <1,2>
}
