// media_smoke.pov -- interior media: smoke from a density pattern.
// Demonstrates: scattering type 5 (Henyey-Greenstein, eccentricity 0.5: forward
// scattering, the back light shines through the smoke) with absorption, in a box whose
// density is a bozo pattern with turbulence through a density_map; the media moves with
// the object (rotate). A light in front and one behind; shadow rays through the smoke
// dim the floor behind it.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.5, -5> look_at <0, 0.8, 0> angle 50 }
light_source { <-3, 5, -4> rgb 0.8 }
light_source { <1, 3, 6> rgb <1.5, 1.3, 1> }
background { rgb <0.3, 0.35, 0.45> }

plane { y, 0 pigment { checker rgb 0.8, rgb 0.4 } }

box { <-0.8, 0, -0.5>, <0.8, 1.3, 0.5>
  pigment { rgbt 1 } finish { ambient 0 diffuse 0 }
  interior {
    media {
      scattering { 5, <0.9, 0.9, 0.8> eccentricity 0.5 }
      absorption 0.3
      samples 2 aa_level 1
      density {
        bozo turbulence 0.6 scale 0.5
        density_map { [0 rgb 0] [0.4 rgb 0] [0.7 rgb 0.8] [1 rgb 1.6] }
      }
    }
  }
  hollow
  rotate 20*y
}
