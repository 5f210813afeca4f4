#version 3.7;
sphere { 0, 1 pigment { bozo pigment_map { [0 rgb 1 } } }
