#version 3.7;
sphere { 0, 1 normal { average bump_size 2 } }
