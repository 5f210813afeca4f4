#version 3.7;
#macro M(A)
  sphere { 0, A }
