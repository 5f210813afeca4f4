// refraction.pov -- refraction through a glass sphere.
// Demonstrates: a clear glass sphere (interior ior 1.5) over a checker floor; the
// floor is seen inverted and magnified through the sphere (Snell's law at the entry
// and the exit surface), next to a smaller solid sphere for comparison. A little
// Fresnel reflection and a phong highlight make the glass read as glass.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 2.5, -6> look_at <0, 0.8, 0> angle 45 }
background { rgb <0.6, 0.7, 0.9> }
light_source { <-6, 10, -8> rgb 1 }

plane { y, 0 pigment { checker rgb <0.95, 0.95, 0.9>, rgb <0.8, 0.15, 0.1> scale 0.5 } }

sphere { <0, 1.1, 0>, 1.1
  pigment { rgbf <0.98, 0.98, 1.0, 0.95> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 150 reflection { 0, 1 fresnel on } conserve_energy }
  interior { ior 1.5 }
}
sphere { <2.0, 0.45, 1.2>, 0.45 pigment { rgb <0.2, 0.5, 0.9> } finish { phong 0.5 } }
