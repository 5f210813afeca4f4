// tiles_irid.pov -- a tiles texture (layered tiles, transformed), irid on a shiny sphere with
// irid_wavelength, and ripples with number_of_waves 4.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 irid_wavelength <0.25, 0.18, 0.14> number_of_waves 4 }
camera { location <0, 3, -7> look_at <0, 0.5, 0> angle 50 }
background { rgb <0.2, 0.25, 0.3> }
light_source { <-5, 8, -6> rgb 1 }
light_source { <6, 4, -3> rgb 0.4 }
plane { y, 0
  texture {
    tiles {
      texture { pigment { rgb <0.9, 0.85, 0.7> } finish { specular 0.3 } }
      tile2
      texture { pigment { rgb <0.1, 0.2, 0.5> } }
      texture { pigment { gradient x color_map { [0 rgbt 1] [0.5 rgbt <1, 0, 0, 0.4>] [1 rgbt 1] } } }
    }
    scale 0.8 rotate 20*y
  }
}
sphere { <-1.3, 1, 0>, 1
  pigment { rgb <0.5, 0.45, 0.4> }
  finish { diffuse 0.5 specular 0.6 roughness 0.02 reflection 0.2 irid { 0.4 thickness 0.7 turbulence 0.3 } }
}
sphere { <1.3, 1, 0>, 1
  pigment { rgb <0.3, 0.5, 0.3> }
  normal { ripples 0.6 scale 0.3 }
  finish { phong 0.6 irid { 0.6 thickness 0.25 } }
}
