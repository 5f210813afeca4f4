#version 3.7;
blob { sphere { 0, 1, 1 pigment { rgb 1 } } }
