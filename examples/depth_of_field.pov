// depth_of_field.pov -- focal blur (a thin-lens camera).
// Demonstrates: camera aperture, blur_samples and focal_point: a row of spheres
// going into the distance; the middle one (at the focal point) is sharp, the near
// and far ones are blurred; the checker floor is sharp only across the focal plane.
// POV-Ray's focal blur noise is a fixed function of the pixel position (table-driven
// sub-pixel and aperture jitter); povtrace reproduces it, so the image test for this
// scene uses the normal thresholds.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J (focal blur does its own supersampling).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 1.2, -6> look_at <0, 0.6, 0> angle 45
  aperture 0.4
  blur_samples 20, 40
  focal_point <0, 0.5, 0>
  confidence 0.9
  variance 1/1000
}
background { rgb <0.6, 0.7, 0.9> }
light_source { <-5, 10, -8> rgb 1 }

plane { y, 0 pigment { checker rgb 0.9, rgb <0.25, 0.3, 0.5> scale 0.5 } }

sphere { <-1.6, 0.5, -3>, 0.5 pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.6 } }
sphere { < 0.0, 0.5,  0>, 0.5 pigment { rgb <0.1, 0.8, 0.2> } finish { phong 0.6 } }
sphere { < 1.6, 0.5,  4>, 0.5 pigment { rgb <0.2, 0.3, 0.9> } finish { phong 0.6 } }
sphere { < 3.2, 0.5,  9>, 0.5 pigment { rgb <0.9, 0.8, 0.1> } finish { phong 0.6 } }
