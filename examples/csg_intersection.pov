// csg_intersection.pov -- CSG intersection.
// Demonstrates: intersection { } keeps only the volume common to all children.
// Left: box and sphere intersected (a cube with rounded corners cut by the sphere).
// Middle: three cylinders along x, y, z intersected (a Steinmetz solid). Right: a
// lens from two spheres. Children textured differently show which child supplies
// each piece of surface.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.2, -7> look_at <0, 0.9, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

intersection {
  box { <-0.8, -0.8, -0.8>, <0.8, 0.8, 0.8> pigment { rgb <0.9, 0.3, 0.2> } }
  sphere { 0, 1.05 pigment { rgb <0.95, 0.85, 0.3> } }
  finish { phong 0.4 }
  rotate y*35
  translate <-2.3, 0.8, 0>
}
intersection {
  cylinder { <-1, 0, 0>, <1, 0, 0>, 0.8 pigment { rgb <0.2, 0.7, 0.3> } }
  cylinder { <0, -1, 0>, <0, 1, 0>, 0.8 pigment { rgb <0.2, 0.4, 0.9> } }
  cylinder { <0, 0, -1>, <0, 0, 1>, 0.8 pigment { rgb <0.9, 0.9, 0.9> } }
  finish { phong 0.4 }
  rotate <20, 30, 0>
  translate <0, 1.0, 0>
}
intersection {
  sphere { <-0.75, 0, 0>, 1 }
  sphere { < 0.75, 0, 0>, 1 }
  pigment { rgb <0.8, 0.4, 0.9> }
  finish { phong 0.6 }
  rotate <0, -25, 20>
  translate <2.3, 0.8, 0>
}
