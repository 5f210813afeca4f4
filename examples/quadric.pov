// quadric.pov -- second-degree surfaces from quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }.
// Demonstrates: A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0,
// negative inside: an ellipsoid (bounded on its own), a one-sheet hyperboloid and a
// paraboloid cut to size by intersection with boxes (unbounded quadrics in CSG), and a
// tilted elliptic cylinder from the mixed terms, clipped_by a sphere.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.5, -8> look_at <0, 1, 0> angle 48 }
background { rgb <0.55, 0.65, 0.8> }
light_source { <-6, 10, -8> rgb 1 }
light_source { <6, 5, -4> rgb 0.35 shadowless }
plane { y, 0 pigment { checker rgb 0.85, rgb 0.55 } }

// ellipsoid x^2/1 + y^2/0.36 + z^2/0.49 = 1
quadric { <1, 2.7778, 2.0408>, <0, 0, 0>, <0, 0, 0>, -1
  translate <-2.4, 0.6, 0.5> pigment { rgb <0.9, 0.35, 0.2> } finish { phong 0.6 } }

// one-sheet hyperboloid x^2 - y^2 + z^2 = 0.16, cut to a vase by a box
intersection {
  quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.16 }
  box { <-2, -1.2, -2>, <2, 1.2, 2> }
  translate <0, 1.2, 0.6>
  pigment { rgb <0.3, 0.6, 0.9> } finish { phong 0.5 }
}

// paraboloid y = x^2 + z^2 (inside above it), cut by a box: a bowl
intersection {
  quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 }
  box { <-1.5, 0, -1.5>, <1.5, 1.1, 1.5> }
  translate <2.4, 0.05, 0.8>
  pigment { rgb <0.4, 0.8, 0.35> } finish { phong 0.4 }
}

// elliptic cylinder with a mixed term (x^2 + xz + z^2 = 0.12), clipped to a sphere
quadric { <1, 0, 1>, <0, 1, 0>, <0, 0, 0>, -0.12
  clipped_by { sphere { 0, 0.9 } }
  rotate z*30 translate <0.2, 0.9, -2.2>
  pigment { rgb <0.85, 0.8, 0.3> } finish { phong 0.7 } }
