// prism_torus.pov -- speed bench (issue 20): a totally reflecting glass prism beside a glass torus.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }
camera { location <0, 2.2, -5.5> look_at <0, 0.7, 0> angle 50 }
background { rgb <0.55, 0.65, 0.8> }
light_source { <-5, 9, -7> rgb 1 }
light_source { <5, 4, -5> rgb 0.35 }
plane { y, 0 pigment { checker rgb 0.95, rgb <0.2, 0.35, 0.6> scale 0.5 } }
#declare Glass = material { texture { pigment { rgbf <0.98, 1, 0.98, 0.96> }
  finish { ambient 0 diffuse 0.04 phong 0.8 phong_size 150 reflection { 0.04, 1 fresnel on } conserve_energy } }
  interior { ior 1.55 } }
// right-angle prism: light entering a short face is totally reflected at the long one
prism { linear_sweep linear_spline 0, 1.4, 4, <-0.8, 0>, <0.8, 0>, <0, 0.8>, <-0.8, 0>
  material { Glass } rotate x*-90 rotate y*30 translate <-1.3, 0.01, 0.3> }
torus { 0.8, 0.3 material { Glass } rotate x*-60 translate <1.3, 0.95, 0> }
torus { 0.45, 0.15 pigment { rgb <0.9, 0.3, 0.1> } finish { phong 0.6 } translate <1.3, 0.15, -1.2> }
