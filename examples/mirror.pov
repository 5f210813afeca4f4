// mirror.pov -- perfect mirror reflection.
// Demonstrates: a flat mirror panel (reflection 1, no diffuse) behind a group of
// coloured spheres, and a chrome sphere, both reflecting the striped wall behind
// the camera and the checker floor. Reflected rays are traced recursively (default
// max_trace_level 5).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <2.5, 2.5, -7> look_at <0, 1, 0> angle 50 }
background { rgb <0.3, 0.4, 0.6> }
light_source { <-5, 8, -6> rgb 1 }

plane { y, 0 pigment { checker rgb 0.9, rgb 0.15 } }
// a striped wall behind the camera: seen only in the mirrors
plane { z, -10 pigment { gradient x color_map { [0 rgb <0.95, 0.75, 0.2>] [0.5 rgb <0.9, 0.25, 0.3>] [1 rgb <0.95, 0.75, 0.2>] } scale 3 } }

// The mirror: a thin box, dark frame around a perfect reflector.
box { <-3.2, 0, 2>, <3.2, 3.2, 2.2> pigment { rgb 0.1 } }
box { <-3.0, 0.2, 1.95>, <3.0, 3.0, 2.0>
  pigment { rgb 0 }
  finish { ambient 0 diffuse 0 reflection 1 }
}

sphere { <-1.5, 0.7, 0>, 0.7 pigment { rgb <0.9, 0.2, 0.2> } finish { phong 0.6 } }
sphere { < 0.0, 0.5, -0.8>, 0.5 pigment { rgb <0.2, 0.8, 0.3> } finish { phong 0.6 } }
// chrome ball: a curved mirror
sphere { < 1.4, 0.8, 0.2>, 0.8
  pigment { rgb 0 }
  finish { ambient 0 diffuse 0 reflection 0.9 phong 0.8 phong_size 80 }
}
