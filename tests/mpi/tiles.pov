// povtrace's MPI tests (tests/mpi): edges everywhere, so that every anti-aliasing method
// resamples across the 64-pixel tiles the ranks share; the clock moves the sphere.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0,-4> look_at 0 angle 50 }
light_source { <3,4,-5> rgb 1 }
plane { z, 1 pigment { checker rgb 1 rgb <0.1,0.2,0.6> scale 0.31 } }
sphere { <-0.4 + clock,0.1,0>, 0.9 pigment { rgb <1,0.4,0.2> } finish { specular 0.6 } }
box { <0.3,-1,-0.5>, <1.3,0.2,0.5> rotate 30*y pigment { rgbt <0.2,1,0.3,0.4> } }
