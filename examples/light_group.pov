// light_group: a group's lights light only its own objects; global_lights on lets the
// scene's lights in too; an inner group's objects see only the inner group's lights.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -9> look_at <0, 1, 0> angle 50 }
light_source { <-6, 10, -6> rgb 0.8 }                      // global
background { rgb <0.1, 0.1, 0.15> }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
sphere { <-3, 1, 0>, 0.9 pigment { rgb 1 } }               // global light only

light_group {                                             // red light, no global lights
  light_source { <2, 5, -6> rgb <1, 0.2, 0.1> }
  sphere { <-1, 1, 0>, 0.9 pigment { rgb 1 } }
  light_group {                                           // inner: green light only
    light_source { <0, 6, -3> rgb <0.2, 1, 0.2> }
    box { <-1.6, 0, -1.8>, <-0.4, 0.5, -1.2> pigment { rgb 1 } }
  }
}

light_group {                                             // blue light and the global one
  light_source { <6, 2, -4> rgb <0.2, 0.3, 1> }
  union {
    sphere { <1.2, 1, 0>, 0.9 }
    cylinder { <1.2, 0, 0>, <1.2, 2.3, 0>, 0.2 }
    pigment { rgb 1 } finish { phong 0.5 }
  }
  global_lights on
  translate x * 0.3
}

light_group {                                             // a group without objects: its light lights nothing
  light_source { <0, 1, -3> rgb 5 }
}
sphere { <3.4, 0.7, 0>, 0.7 pigment { rgb <1, 0.9, 0.6> } }
