// SDL splines: beads along the same five points by each spline type (linear, quadratic,
// cubic = Catmull-Rom, natural), one row per type, and a background whose colour comes from a
// spline function, function { spline { ... } }, through a pigment function.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
light_source { <-5, 10, -20> rgb 1 }
#declare P = spline { linear_spline
  0, <-3, 0, 0>  1, <-1.5, 0.6, 0>  2.5, <0, -0.4, 0>  3, <1.5, 0.5, 0>  4, <3, 0, 0> }
#macro Beads(S, Y, C)
  #for (I, -0.5, 4.5, 0.05)
    sphere { S(I) + Y*y, 0.06 pigment { rgb C } }
  #end
#end
Beads(spline { P linear_spline }, 2.2, <1, 0.3, 0.2>)
Beads(spline { P quadratic_spline }, 0.8, <0.9, 0.8, 0.2>)
Beads(spline { P cubic_spline }, -0.6, <0.3, 0.9, 0.3>)
Beads(spline { P natural_spline }, -2.0, <0.3, 0.5, 1>)
#declare Shade = function { spline { natural_spline 0, <0.1, 0.1, 0.2> 0.4, <0.3, 0.1, 0.1> 0.7, <0.1, 0.3, 0.2> 1, <0.2, 0.2, 0.4> } }
plane { z, 1 pigment { function { Shade((x + 4) / 8).x } color_map { [0 rgb 0] [0.5 rgb <0.5, 0.6, 1>] } } finish { ambient 1 diffuse 0 } }
