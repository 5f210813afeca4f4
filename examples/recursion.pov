// recursion.pov -- two facing mirrors and the recursion limit.
// Demonstrates: recursive reflection between two parallel mirrors, giving a
// corridor of ever smaller copies of the spheres between them. Each bounce costs one
// trace level; with max_trace_level 12 the corridor ends in black after 11
// reflections (POV-Ray returns black, not the background, at the limit).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera { location <-1.2, 1.6, -2.6> look_at <0.6, 1.0, 3> angle 60 }
background { rgb <0.5, 0.6, 0.8> }
light_source { <0, 6, 0> rgb 1 }

plane { y, 0 pigment { checker rgb 0.85, rgb <0.3, 0.3, 0.35> scale 0.5 } }

// two mirrors facing each other along z, slightly tinted so the copies darken
#declare MirrorFinish = finish { ambient 0 diffuse 0.05 reflection rgb <0.92, 0.95, 0.9> }
box { <-3.5, 0, 3>, <3.5, 6, 3.1> pigment { rgb 0 } finish { MirrorFinish } }
box { <-3.5, 0, -3.1>, <3.5, 6, -3> pigment { rgb 0 } finish { MirrorFinish } }

sphere { <0.6, 0.5, 0>, 0.5 pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.5 } }
sphere { <-0.6, 0.35, 1.2>, 0.35 pigment { rgb <0.1, 0.6, 0.9> } finish { phong 0.5 } }
cylinder { <1.6, 0, 0.5>, <1.6, 1.8, 0.5>, 0.12 pigment { rgb <0.95, 0.8, 0.1> } }
