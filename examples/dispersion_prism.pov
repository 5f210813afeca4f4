// Dispersion: a glass prism and a glass ball in front of a black and white wall split its
// edges into coloured fringes (interior dispersion, dispersion_samples; docs/photons.md).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 0.5, -5> look_at <0, 0.3, 0> angle 40 }
light_source { <-4, 6, -8> color rgb 1 }
plane { z, 3 pigment { checker rgb 0.02 rgb 1.2 scale 0.35 } finish { ambient 1 diffuse 0 } }
prism { linear_sweep linear_spline -0.6, 1.0, 4, <-0.5, -0.35>, <0.5, -0.35>, <0, 0.5>, <-0.5, -0.35>
  translate <-1.1, 0, 0>
  pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 dispersion 1.12 dispersion_samples 10 }
}
sphere { <1.0, 0.3, 0>, 0.7
  pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }
  interior { ior 1.4 dispersion 1.2 }
}
