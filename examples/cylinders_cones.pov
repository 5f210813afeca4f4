// cylinders_cones.pov -- cylinders and cones, closed and open.
// Demonstrates: closed cylinder (caps), open cylinder (a tube: its inside visible),
// a cone to a point, a truncated cone (frustum) with caps, an open frustum, all at
// different orientations, on a checker floor.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.5, -7> look_at <0, 0.8, 0> angle 52 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

cylinder { <-2.8, 0, 0.5>, <-2.8, 1.6, 0.5>, 0.5 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
// open tube standing on the floor: seen from above, its inside and the floor in it show
cylinder { <-1.2, 0, -0.9>, <-1.2, 0.45, -0.9>, 0.6 open pigment { rgb <0.95, 0.85, 0.3> } finish { phong 0.5 } }
cone { <0.5, 0, 0.8>, 0.6, <0.5, 1.9, 0.8>, 0 pigment { rgb <0.3, 0.7, 0.3> } finish { phong 0.5 } }
cone { <1.5, 0, -1.0>, 0.5, <1.5, 0.9, -1.0>, 0.25 pigment { rgb <0.3, 0.4, 0.9> } finish { phong 0.5 } }
// open frustum, tilted: a lampshade
cone { <0, 0, 0>, 0.7, <0, 0.8, 0>, 0.35 open
  rotate x*-35 translate <2.9, 0.9, 0.8>
  pigment { rgb <0.8, 0.4, 0.9> } finish { phong 0.5 } }
