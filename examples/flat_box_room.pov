// flat_box_room.pov -- a room whose walls, floor and ceiling are boxes of zero thickness.
// Demonstrates: box { <-4,0,4>, <4,3,4> } (flat in z) is a two-sided rectangle, as in
// POV-Ray: seen from inside the room and from outside, lit from both sides, casting shadows.
// The back wall is a difference of a flat box and a box (a window); a union of flat boxes
// makes a small shelf, and a flat square in a merge with a sphere is hidden inside it.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.7, -3.6> look_at <0.3, 1.3, 2> angle 70 }
background { rgb <0.5, 0.7, 1.0> }
light_source { <0.5, 2.6, -1> rgb 0.8 }
light_source { <6, 8, 14> rgb 0.7 }         // outside, shining in through the window

#declare Wall = texture { pigment { rgb <0.9, 0.85, 0.75> } finish { diffuse 0.7 ambient 0.15 } }

union {
  box { <-4, 0, -4>, <4, 0, 4> texture { pigment { checker rgb 0.8, rgb 0.35 } } }   // floor
  box { <-4, 3, -4>, <4, 3, 4> }                                                     // ceiling
  box { <-4, 0, -4>, <-4, 3, 4> }                                                    // left
  box { <4, 0, -4>, <4, 3, 4> pigment { rgb <0.6, 0.75, 0.9> } }                     // right
  box { <-4, 0, -4>, <4, 3, -4> }                                                    // behind the camera
  difference {                                                                       // back, with a window
    box { <-4, 0, 4>, <4, 3, 4> }
    box { <-0.5, 1, 3>, <1.5, 2.3, 5> }
  }
  texture { Wall }
}

// a shelf of flat boxes on the left wall
union {
  box { <-4, 1.2, 0>, <-3.3, 1.2, 2> }
  box { <-3.3, 1.0, 0>, <-3.3, 1.2, 2> }
  pigment { rgb <0.7, 0.3, 0.2> }
}

// a flat disc-like cut through a ball, merged: the part inside the ball is gone
merge {
  sphere { <1.8, 0.6, 2>, 0.6 }
  box { <1.0, 0.6, 1.2>, <2.6, 0.6, 2.8> }
  pigment { rgb <0.2, 0.6, 0.3> }
}
sphere { <-1.5, 0.5, 1.5>, 0.5 pigment { rgb <0.9, 0.8, 0.2> } finish { phong 0.5 } }
