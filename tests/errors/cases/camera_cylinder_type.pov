#version 3.7;
camera { cylinder 7 location <0, 1, -3> look_at 0 }
