// Bench (issue 15): a glowing sphere of emitting media with a spherical density.
#version 3.7;
#ifndef (Samples) #declare Samples = 0; #end  // > 0: more media samples (the converged reference)
global_settings { assumed_gamma 1 }
camera { location <0, 1, -6> look_at <0, 1, 0> angle 50 }
light_source { <-5, 8, -5> rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { 0, 1
  pigment { rgbt 1 } hollow
  interior { media { emission rgb <1, 0.6, 0.2> * 2
                     #if (Samples > 0) samples Samples, Samples #end
                     density { spherical color_map { [0 rgb 0] [1 rgb 1] } } } }
  scale 1.5 translate y * 1.5
}
