// csg_grid.pov -- speed bench (issue 20): a grid of macro-built CSG pieces.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 7, -9> look_at <0, 0, 0> angle 50 }
background { rgb <0.6, 0.7, 0.9> }
light_source { <-6, 12, -8> rgb 1 }
light_source { <8, 6, -6> rgb 0.3 shadowless }
plane { y, 0 pigment { rgb 0.7 } }
#macro Piece(P, K)
  difference {
    intersection { box { -0.4, 0.4 } sphere { 0, 0.52 } }
    cylinder { -x, x, 0.18 } cylinder { -y, y, 0.18 } cylinder { -z, z, 0.18 }
    pigment { rgb <0.5 + 0.5 * mod(K, 2), 0.4 + 0.1 * mod(K, 5), 0.8 - 0.1 * mod(K, 7)> }
    finish { phong 0.5 }
    rotate <15 * K, 25 * K, 0> translate P
  }
#end
#declare K = 0;
#declare I = -5;
#while (I <= 5)
  #declare J = -4;
  #while (J <= 4)
    Piece(<I * 1.05, 0.55, J * 1.05>, K)
    #declare K = K + 1;
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
