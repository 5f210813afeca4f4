// fog_constant.pov -- two constant fogs (fog_type 1) over a long checker floor.
// Demonstrates: fog distance, a fog colour with filter (tints what is behind it) and one
// with transmit (a floor on how much shows through), two fogs at once, the fog on the sky.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.5, -6> look_at <0, 1, 0> angle 60 }
background { rgb <0.2, 0.3, 0.6> }
light_source { <-5, 10, -8> rgb 1 }

fog { distance 14 color rgbf <0.9, 0.85, 0.7, 0.4> }
fog { fog_type 1 distance 30 color rgbt <0.3, 0.5, 0.4, 0.35> }

plane { y, 0 pigment { checker rgb 0.9, rgb <0.2, 0.25, 0.3> } }
#for (i, 0, 6)
  sphere { <-2 + mod(i, 3) * 2, 0.7, i * 4>, 0.7 pigment { rgb <0.9, 0.2 + i * 0.1, 0.2> } finish { phong 0.5 } }
#end
