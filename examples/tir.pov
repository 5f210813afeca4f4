// tir.pov -- total internal reflection in a right-angle glass prism (CSG).
// Demonstrates: a prism made as intersection { box, plane } (cross-section a right
// triangle). Looking into its front face, the rays hit the hypotenuse at 45 degrees,
// beyond glass's critical angle (41.8 degrees for ior 1.5): they are totally
// reflected and leave through the left face, so the front face shows the GREEN
// column standing off to the left, not the RED column standing right behind the
// prism (its top, taller than the prism, peeks out above).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera { location <0, 1.2, -7> look_at <0, 0.4, 0> angle 40 }
background { rgb <0.25, 0.3, 0.4> }
light_source { <3, 8, -8> rgb 1 }

plane { y, -1 pigment { checker rgb 0.8, rgb 0.5 } }

// the prism: legs on the z = -1 (front) and x = -1 (left) faces, hypotenuse facing +x+z
intersection {
  box { <-1, -1, -1>, <1, 1, 1> }
  plane { <1, 0, 1>, 0 }
  pigment { rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 phong 0.5 phong_size 100 }
  interior { ior 1.5 }
}

// seen by TIR through the front face
cylinder { <-4, -1, 0>, <-4, 1.5, 0>, 0.6 pigment { rgb <0.1, 0.8, 0.2> } }
// right behind the prism: hidden by TIR
cylinder { <0.2, -1, 3>, <0.2, 1.5, 3>, 0.6 pigment { rgb <0.9, 0.1, 0.1> } }
// a wall behind
plane { z, 8 pigment { gradient x color_map { [0 rgb <0.9, 0.9, 0.3>] [0.5 rgb <0.3, 0.3, 0.9>] [1 rgb <0.9, 0.9, 0.3>] } scale 6 } }
