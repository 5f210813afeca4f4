// sor.pov -- surfaces of revolution.
// Demonstrates: sor { n, <radius, height>... } with its base and cap discs (a vase), an
// open one (a bowl: only the curved surface). A sor cut out of a glass cylinder is left out
// of this reference: POV-Ray speckles on it (about 1% of the pixels; see README).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 3.2, -7> look_at <0, 0.9, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

sor { 8, <0, -0.1>, <0.4, 0>, <0.55, 0.4>, <0.35, 0.9>, <0.2, 1.3>, <0.3, 1.6>, <0.35, 1.7>, <0.3, 1.9>
  translate <-1.8, 0, 0.6> pigment { rgb <0.9, 0.6, 0.2> } finish { phong 0.6 } }

sor { 6, <0.1, -0.2>, <0.2, 0>, <0.6, 0.3>, <0.8, 0.6>, <0.85, 0.7>, <0.9, 0.9> open
  translate <1.6, 0.05, 1.2> pigment { rgb <0.3, 0.5, 0.9> } finish { phong 0.6 } }

