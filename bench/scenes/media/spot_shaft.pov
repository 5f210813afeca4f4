// Bench (issue 15): a spotlight shaft through scattering media in a hollow room.
#version 3.7;
#ifndef (Samples) #declare Samples = 0; #end  // > 0: more media samples (the converged reference)
global_settings { assumed_gamma 1 }
camera { location <0, 2, -9> look_at <0, 1.5, 0> angle 60 }
light_source { <3, 7, 2> rgb 3 spotlight point_at <-1, 0, 0> radius 12 falloff 16 tightness 5 }
light_source { <0, 3, -8> rgb 0.15 shadowless media_interaction off }
box { <-6, 0, -10>, <6, 8, 6>
  pigment { rgb 0.7 } hollow
  interior { media { scattering { 1, rgb 0.06 } method 3 intervals 1 samples (Samples > 0 ? Samples : 10), (Samples > 0 ? Samples : 10) } }
}
sphere { <-1, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } }
box { <1, 0, 1>, <2.5, 3, 2.5> pigment { rgb <0.2, 0.4, 0.9> } }
