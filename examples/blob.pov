// blob.pov -- blobs.
// Demonstrates: blob { threshold, sphere and cylinder components with strengths (one
// negative), a scaled component (an ellipsoid), the old `component` syntax }, and a blob cut
// out of a glass box (refraction through the blob's exact spans).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 3.5, -7.5> look_at <0, 0.8, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

blob {
  threshold 0.6
  sphere { <-0.6, 0, 0>, 1.1, 1 }
  sphere { <0.6, 0, 0>, 1.1, strength 1 scale <1, 1.4, 1> }
  cylinder { <-1, -0.5, 0.6>, <1, 0.9, 0.6>, 0.45, 1.6 }
  sphere { <0, 0.9, -0.6>, 0.6, -0.7 }
  component 1, 0.8, <0, 1.2, 0>
  translate <-1.6, 1.1, 0.5>
  pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.7 }
}

difference {
  box { <-0.9, 0.01, -0.9>, <0.9, 1.6, 0.9> }
  blob { threshold 0.5 sphere { <0, 0, 0>, 1, 1 } sphere { <0.5, 0.6, 0>, 0.9, 1 } translate <0, 0.9, -0.7> }
  translate <1.7, 0, 0.3>
  pigment { rgbf <0.9, 1, 0.95, 0.9> } finish { phong 0.8 reflection 0.05 } interior { ior 1.4 }
}
