// superellipsoid.pov -- superellipsoid { <e, n> }.
// Demonstrates: a rounded box <0.2, 0.2>, a sphere <1, 1> beside an octahedron-like <2, 2>
// (convex: one span per ray), a pinched star <2.5, 2.5> (non-convex: several spans per
// ray), a cylinder-like <0.25, 1> and a glass lens: a superellipsoid cut out of a glass
// box, so refraction passes through its surfaces (exact CSG spans).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 3.2, -7> look_at <0, 0.8, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

superellipsoid { <0.2, 0.2> scale 0.5 rotate y*30 translate <-2.4, 0.5, 0.8>
  pigment { rgb <0.9, 0.6, 0.2> } finish { phong 0.6 } }
superellipsoid { <1, 1> scale 0.5 translate <-1.1, 0.5, 1.4>
  pigment { rgb <0.3, 0.5, 0.9> } finish { phong 0.6 } }
superellipsoid { <2, 2> scale 0.6 rotate <20, 30, 0> translate <0.3, 0.7, 1.6>
  pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.6 } }
superellipsoid { <2.5, 2.5> scale 0.7 rotate <0, 25, 10> translate <1.8, 0.9, 1.0>
  pigment { rgb <0.8, 0.3, 0.6> } finish { phong 0.6 } }
superellipsoid { <0.25, 1> scale <0.4, 0.4, 0.6> rotate x*90 translate <2.7, 0.6, -0.8>
  pigment { rgb <0.9, 0.9, 0.3> } finish { phong 0.6 } }

difference {
  box { <-0.9, 0, -0.3>, <0.9, 1.3, 0.3> }
  superellipsoid { <0.5, 1.5> scale <0.55, 0.45, 0.6> translate <0, 0.65, 0> }
  rotate y*-10 translate <-0.4, 0, -1.6>
  pigment { rgbf <0.95, 0.98, 1, 0.9> } finish { phong 0.8 reflection 0.05 }
  interior { ior 1.5 }
}
