#version 3.7;
sphere { 0, 1 pigment { object { 2 rgb 1, rgb 0 } } }
