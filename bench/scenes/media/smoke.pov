// Bench (issue 15): smoke - absorbing and scattering media shaped by a turbulent density.
#version 3.7;
#ifndef (Samples) #declare Samples = 0; #end  // > 0: more media samples (the converged reference)
global_settings { assumed_gamma 1 }
camera { location <0, 2, -7> look_at <0, 1.5, 0> angle 55 }
light_source { <-6, 9, -4> rgb 1.5 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 } }
box { <-2, 0, -2>, <2, 4, 2>
  pigment { rgbt 1 } hollow
  interior { media {
    absorption rgb 0.6 scattering { 1, rgb 0.4 }
    density { bozo turbulence 0.6 octaves 3 scale 0.7
              density_map { [0 rgb 0] [0.5 rgb 0.2] [1 rgb 1.5] } }
    method 3 samples (Samples > 0 ? Samples : 4), (Samples > 0 ? Samples : 4) } }
}
