#version 3.7;
plane { y, 0 pigment { image_map { function 0, 4 { x } } } }
