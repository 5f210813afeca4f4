#version 3.7;
#declare S = spline { 0, <1,2> 1, <2,3> }
#declare V = S(0.5, bezier_spline);
