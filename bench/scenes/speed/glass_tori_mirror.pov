// glass_tori_mirror.pov -- speed bench (issue 20): glass tori inside a mirror sphere,
// max_trace_level 11 (most rays bounce until the level ends).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 11 }
camera { location <0, 0.5, -3.2> look_at <0, 0, 0> angle 60 }
light_source { <0, 2.5, -1.5> rgb 1 }
light_source { <-1.5, -1, -2> rgb 0.3 }
sphere { 0, 4 pigment { rgb 1 } finish { ambient 0.02 diffuse 0.1 reflection 0.85 } }
#declare Glass = material { texture { pigment { rgbf <0.95, 1, 0.97, 0.93> }
  finish { ambient 0 diffuse 0.05 phong 0.8 phong_size 80 reflection { 0.05, 1 fresnel on } } }
  interior { ior 1.5 } }
torus { 1, 0.25 material { Glass } rotate x*70 }
torus { 1, 0.25 material { Glass } rotate z*70 translate <0.9, 0, 0.4> }
torus { 0.6, 0.15 material { Glass } rotate <30, 0, 40> translate <-1.2, -0.6, 0.8> }
sphere { <0, -1.4, 1.4>, 0.4 pigment { checker rgb <0.9, 0.2, 0.1>, rgb 0.9 scale 0.2 } }
