#version 3.7;
#declare S = "abc;
sphere { 0, 1 }
