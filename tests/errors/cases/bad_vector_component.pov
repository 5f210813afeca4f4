#version 3.7;
sphere { <0,"x",0>, 1 }
