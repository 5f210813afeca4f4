// csg_inverse.pov -- inverse and clipped_by.
// Demonstrates: `inverse` turns an object inside out: intersection { box, sphere
// inverse } equals a box minus the sphere (left). `clipped_by` cuts surfaces away
// without closing them (middle: a sphere clipped by a box, an open bowl tipped
// towards the camera so its inside shows; right: a cylinder clipped by an inverse plane, showing the tube's wall).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.5, -7> look_at <0, 0.8, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

// box minus sphere, written with inverse
intersection {
  box { <-0.8, -0.8, -0.8>, <0.8, 0.8, 0.8> pigment { rgb <0.3, 0.5, 0.9> } }
  sphere { <0, 0.8, 0>, 0.9 inverse pigment { rgb <0.95, 0.8, 0.3> } }
  rotate y*30
  translate <-2.4, 0.8, 0>
}

// an open sphere: only the part inside the box is kept; both sides are visible
sphere { 0, 1
  clipped_by { box { <-2, -2, -2>, <2, 0.1, 2> } }
  pigment { rgb <0.9, 0.3, 0.2> }
  finish { phong 0.5 }
  rotate x*-60
  translate <0, 1.0, 0>
}
// a ball lying in the bowl
sphere { <0, 0.75, 0.25>, 0.3 pigment { rgb <0.95, 0.85, 0.3> } finish { phong 0.5 } }

// a cylinder cut by a slanted half-space; the open end shows the tube's inside
cylinder { <0, 0, 0>, <0, 2, 0>, 0.6
  clipped_by { plane { <0.6, 1, -0.4>, 1.1 } }
  pigment { rgb <0.3, 0.8, 0.4> }
  finish { phong 0.4 }
  translate <2.4, 0, 0>
}
