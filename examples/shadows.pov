// shadows.pov -- hard shadows and the self-shadowing epsilon.
// Demonstrates: a single point light casting sharp shadows of a sphere, a box and a
// thin post (front right) onto a floor and onto each other. The light is low, so the big sphere's
// terminator (where N.L crosses 0) runs across its front: a correct shadow-ray
// epsilon gives a clean, smooth terminator with no "shadow acne" speckles.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J (the image-test settings).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.2, -7> look_at <0, 0.8, 0> angle 50 }
background { rgb <0.55, 0.65, 0.8> }

// Low light from the right: long shadows, terminator visible on the spheres.
light_source { <9, 3.5, -2> rgb 1.2 }

plane { y, 0 pigment { rgb <0.85, 0.82, 0.75> } finish { diffuse 0.8 } }
// back wall catches the shadows as well
plane { z, 4 pigment { rgb <0.75, 0.78, 0.85> } }

sphere { <-0.6, 1.2, 0>, 1.2 pigment { rgb <0.9, 0.25, 0.2> } finish { diffuse 0.9 } }
sphere { < 1.9, 0.5, -1.0>, 0.5 pigment { rgb <0.2, 0.7, 0.3> } finish { diffuse 0.9 } }
box { <1.0, 0, 1.2>, <2.0, 1.6, 2.2> rotate y*20 pigment { rgb <0.3, 0.4, 0.9> } }
cylinder { <1.0, 0, -2.4>, <1.0, 2.4, -2.4>, 0.06 pigment { rgb 0.9 } }
