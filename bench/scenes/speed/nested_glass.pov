// nested_glass.pov -- speed bench (issue 20): glass inside glass inside glass.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 2.5, -6> look_at <0, 1, 0> angle 48 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -6> rgb 1 }
light_source { <6, 5, -4> rgb 0.3 }
plane { y, 0 pigment { checker rgb 0.9, rgb <0.25, 0.3, 0.5> scale 0.6 } }
#declare G = finish { ambient 0 diffuse 0.04 specular 0.6 roughness 0.002 reflection { 0.04, 1 fresnel on } conserve_energy }
box { <-1.1, 0.01, -1.1>, <1.1, 2.21, 1.1>
  pigment { rgbf <0.98, 0.99, 1, 0.96> } finish { G } interior { ior 1.45 } rotate y*25 }
sphere { <0, 1.11, 0>, 0.9 pigment { rgbf <0.9, 1, 0.92, 0.95> } finish { G } interior { ior 1.33 } }
sphere { <0, 1.11, 0>, 0.5 pigment { rgbf <1, 0.6, 0.5, 0.9> } finish { G } interior { ior 1.6 } }
sphere { <0, 1.11, 0>, 0.2 pigment { rgb <0.2, 0.3, 0.9> } finish { phong 0.5 } }
sphere { <2.2, 0.6, -0.5>, 0.6 pigment { rgbf <1, 1, 1, 0.97> } finish { G } interior { ior 1.5 } }
