#version 3.7;
plane { y, 0 texture { material_map { function 2, 2 { x } } } }
