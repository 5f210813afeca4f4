// torus.pov -- tori (quartic intersection).
// Demonstrates: torus { major, minor } at several orientations and aspect ratios:
// a chain of interlocked rings, a fat torus (minor close to major) and a thin ring
// seen edge-on (the hardest case for the quartic root finder: grazing rays).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 0.9, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

// a chain of three rings
torus { 0.6, 0.12 rotate x*90 translate <-2.2, 1.2, 0> pigment { rgb <0.9, 0.7, 0.2> } finish { phong 0.8 metallic } }
torus { 0.6, 0.12 rotate z*90 translate <-1.2, 1.2, 0> pigment { rgb <0.8, 0.8, 0.85> } finish { phong 0.8 metallic } }
torus { 0.6, 0.12 rotate x*90 translate <-0.2, 1.2, 0> pigment { rgb <0.9, 0.7, 0.2> } finish { phong 0.8 metallic } }

// a fat torus lying on the floor
torus { 0.7, 0.45 translate <1.8, 0.45, 0.8> pigment { rgb <0.3, 0.5, 0.9> } finish { phong 0.5 } }
// a thin ring almost edge-on
torus { 0.8, 0.05 rotate x*8 translate <1.5, 1.9, -1.2> pigment { rgb <0.9, 0.2, 0.2> } finish { phong 0.5 } }
