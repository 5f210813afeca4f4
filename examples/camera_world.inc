// camera_world.inc -- the surroundings the camera_*.pov scenes look at: objects on every
// side of the origin (coloured by direction), a checker floor and a gradient sky, so
// that wide and all-round projections show where each ray goes.
global_settings { assumed_gamma 1.0 }
background { rgb <0.3, 0.4, 0.6> }
light_source { <3, 10, -4> rgb 1 }
plane { y, -1 pigment { checker rgb 0.85, rgb 0.25 } }
plane { y, 12 pigment { gradient x color_map { [0 rgb <0.5, 0.6, 0.9>] [1 rgb <0.9, 0.8, 0.6>] } scale 4 } }
sphere { <0, 0, 5>, 1.2 pigment { rgb <0.9, 0.2, 0.2> } finish { phong 0.6 } }   // ahead (+z)
sphere { <5, 0, 0>, 1.2 pigment { rgb <0.2, 0.8, 0.2> } finish { phong 0.6 } }   // right (+x)
sphere { <-5, 0, 0>, 1.2 pigment { rgb <0.2, 0.3, 0.9> } finish { phong 0.6 } }  // left (-x)
sphere { <0, 0, -5>, 1.2 pigment { rgb <0.9, 0.8, 0.2> } finish { phong 0.6 } }  // behind (-z)
box { <-0.6, 3.5, -0.6>, <0.6, 4.7, 0.6> pigment { rgb <0.9, 0.4, 0.9> } }      // above
#for (a, 0, 330, 30)
  cylinder { <0, -1, 7>, <0, 2.5, 7>, 0.25 rotate y * a pigment { rgb <0.8, 0.6, 0.4> } }
#end
