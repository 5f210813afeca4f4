// light_cylinder.pov -- cylinder lights: radius, falloff, tightness.
// Demonstrates: three cylinder lights shining down at a tilt (parallel rays, lit within
// `falloff` of the axis, smoothed between radius and falloff): left a hard edge (radius
// just under falloff), middle a soft edge, right tightness 3 (brightest on the axis); the
// middle beam also passes through a hollow box of scattering media, whose lit interval is
// the part of each ray inside the beam's cylinder.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light 0.3 }

camera { location <0, 4, -8> look_at <0, 0.5, 0> angle 55 }
background { rgb 0 }

plane { y, 0 pigment { rgb 0.9 } }
box { <-6, -1, 3>, <6, 6, 3.5> pigment { rgb 0.8 } }

light_source { <-3, 6, -1> rgb <1, 0.4, 0.3> cylinder point_at <-3.3, 0, 0> radius 0.7 falloff 0.75 }
light_source { <0, 6, -1> rgb <0.4, 1, 0.4> cylinder point_at <0.2, 0, 0.3> radius 0.4 falloff 1.2 }
light_source { <3, 6, -1> rgb <0.5, 0.5, 1.5> cylinder point_at <3.3, 0, 0.5> radius 1 falloff 1.1 tightness 3 }
light_source { <0, 8, -8> rgb 0.2 shadowless }

sphere { <-3.3, 0.5, 0>, 0.5 pigment { rgb 1 } }
box { <-1.2, 1.8, -1.2>, <1.2, 3.4, 1.2>
  pigment { rgbt 1 } finish { ambient 0 diffuse 0 }
  interior { media { scattering { 1, 0.4 } } }
  hollow
}
