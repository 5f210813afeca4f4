// a linear prism needs at least three points
prism { linear_sweep linear_spline 0, 1, 2, <0,0>, <1,0> pigment { rgb 1 } }
