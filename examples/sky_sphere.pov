// sky_sphere.pov -- a layered sky_sphere seen directly and in a mirror ball.
// Demonstrates: sky_sphere with two pigments (a gradient sky below clouds made of a
// transparent bozo layer, the last pigment on top), emission, the sky_sphere's own
// rotate and scale, and a background behind the layers where the clouds let it through
// (the lower sky layer is partly transparent).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.2, -6> look_at <0, 1.6, 0> angle 70 }
background { rgb <0.9, 0.5, 0.2> }

sky_sphere {
  pigment {
    gradient y
    color_map { [0 rgbt <0.95, 0.9, 0.8, 0.6>] [0.3 rgb <0.35, 0.55, 0.9>] [1 rgb <0.1, 0.2, 0.6>] }
  }
  pigment {
    bozo turbulence 0.6 octaves 5
    color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 1, 1>] [0.7 rgbt <1, 0.95, 0.9, 0.2>] [1 rgbf <0.8, 0.8, 0.85, 0.3>] }
    scale <0.3, 0.08, 0.3>
  }
  emission rgb <1.1, 1.0, 0.95>
  rotate <0, 25, 8>
  scale <1, 1.2, 1>
}

light_source { <-5, 8, -6> rgb 1 }
plane { y, 0 pigment { checker rgb 0.8, rgb 0.3 } finish { diffuse 0.8 } }
sphere { <1.2, 1.2, 0>, 1.2 pigment { rgb 0.1 } finish { reflection 0.85 phong 0.6 } }
sphere { <-1.6, 0.7, -0.5>, 0.7 pigment { rgb <0.8, 0.3, 0.3> } }
