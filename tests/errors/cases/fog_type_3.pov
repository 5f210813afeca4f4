#version 3.7;
fog { fog_type 3 distance 10 color rgb 1 }
