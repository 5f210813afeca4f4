#version 3.7;
isosurface { function { x } }
