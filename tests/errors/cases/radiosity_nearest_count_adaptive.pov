#version 3.7;
global_settings { radiosity { count 35 nearest_count 5, 7 } }
sphere { 0, 1 pigment { rgb 1 } }
