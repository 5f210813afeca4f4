#version 3.7;
/* a comment /* nested */
sphere { 0, 1 }
