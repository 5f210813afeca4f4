#version 3.7;
bicubic_patch { type 1 flatness 0.01 u_steps 3 v_steps 3 <0,0,0> }
