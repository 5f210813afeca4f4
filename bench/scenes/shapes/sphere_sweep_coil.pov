// Bench: a sphere_sweep coil (b_spline, 40 spheres) and a linear one, on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 1, 0> angle 45 }
light_source { <-5, 10, -8> rgb 1 }
background { rgb <0.6, 0.7, 0.85> }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }
sphere_sweep {
  b_spline 40,
  #declare I = 0;
  #while (I < 40)
    <1.5 * cos(I * 0.6), 0.3 + I * 0.07, 1.5 * sin(I * 0.6)>, 0.12 + 0.05 * sin(I * 0.3)
    #declare I = I + 1;
  #end
  pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.6 }
}
sphere_sweep {
  linear_spline 5, <-3, 0.3, 1>, 0.3, <-2.5, 2, 0>, 0.2, <-3.5, 3, 1>, 0.25, <-2.8, 3.5, 2>, 0.1, <-2, 1, 2>, 0.3
  pigment { rgb <0.3, 0.7, 0.4> }
}
