#version 3.7;
sphere { 0, 1 pigment { bozo brick_size <1, 2, 3> } }
