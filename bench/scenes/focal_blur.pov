// focal_blur.pov -- benchmark: depth of field.
// Quality knob: Declare=FB=<n> sets blur_samples to n (default 20); confidence/variance are
// set so that all n samples are always taken (no early stop), making FB the only knob.
#version 3.7;
#ifndef (FB) #declare FB = 20; #end
global_settings { assumed_gamma 1.0 }
camera {
  location <0, 1.2, -6> look_at <0, 0.6, 0> angle 45
  aperture 0.35 blur_samples FB focal_point <0, 0.5, 0> confidence 0.999 variance 0
}
background { rgb <0.6, 0.7, 0.9> }
light_source { <-5, 10, -8> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb <0.25, 0.3, 0.5> scale 0.5 } }
sphere { <-1.6, 0.5, -3>, 0.5 pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.6 } }
sphere { < 0.0, 0.5,  0>, 0.5 pigment { rgb <0.1, 0.8, 0.2> } finish { phong 0.6 } }
sphere { < 1.6, 0.5,  4>, 0.5 pigment { rgb <0.2, 0.3, 0.9> } finish { phong 0.6 } }
sphere { < 3.2, 0.5,  9>, 0.5 pigment { rgb <0.9, 0.8, 0.1> } finish { phong 0.6 } }
box { <-0.3, 0, -0.3>, <0.3, 1.4, 0.3> rotate y*20 translate <-0.9, 0, 1.5> pigment { rgb <0.8, 0.8, 0.85> } }
