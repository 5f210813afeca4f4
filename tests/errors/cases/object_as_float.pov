#version 3.7;
#declare B = box { 0, 1 }
sphere { 0, B }
