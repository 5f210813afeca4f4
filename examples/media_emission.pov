// media_emission.pov -- interior media: a glowing gas.
// Demonstrates: emission with a spherical density turned by turbulence and shaped by a
// color_map (two densities multiplying: the second, a gradient, fades it towards the top),
// inside an invisible hollow sphere; a second medium in the same interior adds a
// dimmer blue glow of constant density (several media per object).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0.5, -6> look_at <0, 0, 0> angle 40 }
light_source { <-5, 6, -5> rgb 1 }
background { rgb <0.02, 0.02, 0.05> }

plane { y, -1.3 pigment { checker rgb 0.5, rgb 0.1 } }

sphere { 0, 1.4
  pigment { rgbt 1 } finish { ambient 0 diffuse 0 }
  interior {
    media {
      emission <1.2, 0.6, 0.2>
      density { spherical turbulence 0.4 color_map { [0 rgb 0] [0.5 rgb 0.6] [1 rgb 1.5] } }
      density { gradient y color_map { [0 rgb 1] [1 rgb 0.2] } scale 3 translate -1.5*y }
    }
    media { emission <0.02, 0.04, 0.12> }
  }
  hollow
}
