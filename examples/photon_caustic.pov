// Photons: the caustic of a glass sphere on a plane (docs/photons.md), and a mirror's
// reflected caustic on the same floor.
#version 3.7;
global_settings {
  assumed_gamma 1.0
  photons { spacing 0.02 autostop 0 jitter 0.4 }
}
camera { location <0, 4, -6> look_at <0, 0.6, 0> angle 40 }
light_source { <-2, 7, 4> color rgb 1.2 photons { refraction on reflection on } }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.75> } finish { ambient 0.05 diffuse 0.8 } }
sphere { <0, 1, 0>, 1
  pigment { rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 specular 0.6 roughness 0.005 reflection { 0.05 } }
  interior { ior 1.5 }
  photons { target refraction on reflection off }
}
box { <-2.6, 0, 1.2>, <-2.5, 1.5, 2.6>
  pigment { rgb 0.9 } finish { ambient 0 diffuse 0.1 reflection 0.9 }
  photons { target reflection on }
}
