// Bench (issue 15): fog over a checkered ground under a sky_sphere.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -10> look_at <0, 1.5, 0> angle 60 }
light_source { <-30, 50, -20> rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.9, 1>] [0.4 rgb <0.3, 0.5, 0.9>] [1 rgb <0.1, 0.2, 0.6>] } } }
fog { fog_type 2 distance 20 color rgb <0.8, 0.8, 0.85> fog_offset 0.5 fog_alt 1.5 turbulence 0.4 }
fog { distance 150 color rgbt <0.7, 0.75, 0.8, 0.2> }
plane { y, 0 pigment { checker rgb 1 rgb <0.3, 0.5, 0.3> scale 2 } }
#declare I = 0;
#while (I < 12)
  sphere { <mod(I, 4) * 4 - 6, 1, div(I, 4) * 8>, 1 pigment { rgb <0.9, 0.4 + I / 30, 0.2> } finish { phong 0.5 } }
  #declare I = I + 1;
#end
