#version 3.7;
#declare A = 1/0;
background { rgb 0.5 }
