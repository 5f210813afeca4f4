// camera_ortho.pov -- orthographic camera, sky, matrix and bounded_by.
// Demonstrates: an orthographic camera (parallel rays: no perspective, the
// image plane is `right` x `up` = 8 x 6 units) looking down at an angle with a
// tilted `sky`; an object placed with a shear `matrix`; a union with an explicit
// bounded_by box.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic
  location <4, 6, -8> look_at <0, 0.5, 0>
  right x*8 up y*6
  sky <0.1, 1, 0>
}
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

// a row of identical cubes: with no perspective they all appear the same size
#for (I, 0, 4)
  box { <-0.35, 0, -0.35>, <0.35, 0.7, 0.35> translate <-2.5, 0, -2 + 1.4 * I>
    pigment { rgb <0.9, 0.3 + 0.15 * I, 0.2> } }
#end
// a sheared cube: x += 0.6 y
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5>
  matrix < 1, 0, 0,
           0.6, 1, 0,
           0, 0, 1,
           0, 0, 0 >
  translate <0.3, 0, 0>
  pigment { rgb <0.3, 0.7, 0.4> } finish { phong 0.4 } }
// spheres inside a bounding box
union {
  sphere { <0, 0.5, 0>, 0.5 }
  sphere { <0.8, 0.3, 0.2>, 0.3 }
  sphere { <-0.3, 0.25, 0.8>, 0.25 }
  bounded_by { box { <-0.6, 0, -0.6>, <1.2, 1.05, 1.1> } }
  pigment { rgb <0.3, 0.4, 0.9> } finish { phong 0.6 }
  translate <2.2, 0, 0.5>
}
