// far_origin.pov -- speed bench (issue 20): a small glass and CSG scene far from the origin.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
#declare C = <120000, 3000, -80000>;
camera { location C + <0, 2.4, -6> look_at C + <0, 0.9, 0> angle 48 }
background { rgb <0.55, 0.65, 0.8> }
light_source { C + <-5, 9, -7> rgb 1 }
plane { y, C.y pigment { checker rgb 0.9, rgb <0.3, 0.2, 0.5> scale 0.5 translate C } }
sphere { C + <-1.4, 0.9, 0>, 0.9 pigment { rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0.05 phong 0.8 reflection { 0.04, 1 fresnel on } conserve_energy } interior { ior 1.5 } }
difference { box { -0.8, 0.8 } sphere { 0, 1.0 } cylinder { -z, z, 0.4 }
  pigment { rgb <0.9, 0.6, 0.2> } finish { phong 0.6 } rotate y*30 translate C + <1.2, 0.81, 0.3> }
torus { 0.6, 0.2 pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.5 reflection 0.2 } translate C + <0, 0.2, -1.5> }
