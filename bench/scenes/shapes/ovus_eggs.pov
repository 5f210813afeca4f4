// Bench: 25 ovus eggs on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.5, 0> angle 45 }
light_source { <-5, 10, -8> rgb 1 }
background { rgb <0.6, 0.7, 0.85> }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }
#declare I = 0;
#while (I < 25)
  ovus { 0.4, 0.25 + 0.02 * I
    pigment { rgb <0.5 + 0.02 * I, 0.6, 0.9 - 0.03 * I> } finish { phong 0.5 }
    translate <mod(I, 5) * 1.1 - 2.2, 0.4, div(I, 5) * 1.1 - 2.2>
  }
  #declare I = I + 1;
#end
