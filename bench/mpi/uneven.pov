// MPI load-balance bench (bench/mpi): the cost is uneven across the image. The left third holds
// glass and mirror spheres under an area light (many rays a pixel); the rest is a matte
// plane and sky (a few rays a pixel).
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 }
camera { location <0,1.2,-6> look_at <0,0.6,0> angle 60 }
light_source { <-4,6,-5> rgb 1 area_light <1.5,0,0>, <0,0,1.5>, 5, 5 adaptive 1 jitter }
background { rgb <0.5,0.6,0.8> }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
#declare I = 0;
#while (I < 30)
  #declare X = -3.4 + mod(I, 5) * 0.45;
  #declare Z = -1 + div(I, 5) * 0.5;
  sphere { <X, 0.2 + mod(I * 7, 3) * 0.25, Z>, 0.22
    #if (mod(I, 2) = 0)
      pigment { rgbf <0.9,1,0.95,0.9> } finish { reflection 0.1 } interior { ior 1.5 }
    #else
      pigment { rgb 0.2 } finish { reflection 0.8 specular 0.8 }
    #end
  }
  #declare I = I + 1;
#end
