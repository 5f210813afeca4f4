// Fake caustics (interior caustics N): a bumpy clear water sheet brightens the floor under it
// where the shadow rays cross its perturbed normal head-on (docs/photons.md).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -7> look_at <0, 0, 0> angle 50 }
light_source { <2, 20, -3> color rgb 0.8 }
plane { y, 0 pigment { checker rgb 0.7 rgb 0.45 scale 0.8 } finish { ambient 0.1 diffuse 0.6 } }
box { <-2.5, 1.5, -2.5>, <2.5, 1.6, 2.5>
  pigment { rgbf <0.8, 0.9, 1, 0.9> }
  finish { ambient 0 diffuse 0 }
  normal { bumps 0.6 scale 0.5 }
  interior { ior 1.0 caustics 1.5 }
  no_image
}
sphere { <1.5, 0.6, 0.5>, 0.6 pigment { rgbf <1, 0.9, 0.8, 0.8> } interior { ior 1.0 caustics 0.7 } }
