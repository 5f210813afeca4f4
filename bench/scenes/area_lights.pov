// area_lights.pov -- benchmark: soft shadows from two area lights.
// Quality knobs: Declare=AL=<n> sets each light's grid to n x n (default 5), Declare=ALAD=<k>
// its adaptive level (default 1);
// jitter off (deterministic). The reference uses a large grid.
#version 3.7;
#ifndef (AL) #declare AL = 5; #end
#ifndef (ALAD) #declare ALAD = 1; #end
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -8> look_at <0, 0.7, 0> angle 50 }
background { rgb <0.5, 0.6, 0.8> }
light_source { <-4, 8, -3> rgb 0.8 area_light <3, 0, 0>, <0, 0, 3>, AL, AL adaptive ALAD }
light_source { <5, 5, -6> rgb 0.4 area_light <2, 0, 0>, <0, 2, 0>, AL, AL adaptive ALAD }
plane { y, 0 pigment { rgb <0.9, 0.88, 0.82> } }
sphere { <-1.6, 0.9, 0.4>, 0.9 pigment { rgb <0.85, 0.3, 0.2> } finish { phong 0.4 } }
sphere { <0.9, 1.8, -0.6>, 0.5 pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.4 } }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> rotate y*30 translate <1.4, 0, 1.6> pigment { rgb <0.3, 0.75, 0.3> } }
cylinder { <2.9, 0, 0.2>, <2.9, 2.8, 0.2>, 0.12 pigment { rgb 0.95 } }
torus { 0.6, 0.15 rotate x*90 translate <-0.2, 0.75, 2.2> pigment { rgb <0.9, 0.8, 0.2> } }
cone { <-3, 0, 2>, 0.6, <-3, 1.8, 2>, 0 pigment { rgb <0.7, 0.4, 0.9> } }
