#version 3.7;
sphere { 0, 1 pigment { tiling 25 } }
