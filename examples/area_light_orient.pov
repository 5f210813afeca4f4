// An oriented area light that is not written circular: POV-Ray makes every `orient` light
// circular (with a warning), so its lightlets lie on a disc facing each point. A horizontal
// light (axes along x and z) above the objects, plus an oriented one with a single row,
// which POV-Ray makes circular and then, having one point along an axis, not circular.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -8> look_at <0, 0.7, 0> angle 50 }
background { rgb <0.5, 0.6, 0.8> }
light_source { <-3, 6, -2> rgb 0.8 area_light 3 * x, 3 * z, 5, 5 adaptive 1 orient }
light_source { <4, 3, -4> rgb 0.3 area_light 2 * x, 2 * y, 1, 4 adaptive 1 orient }
plane { y, 0 pigment { rgb <0.9, 0.88, 0.82> } }
sphere { <-1.6, 0.9, 0.4>, 0.9 pigment { rgb <0.85, 0.3, 0.2> } finish { phong 0.4 } }
sphere { <0.9, 1.8, -0.6>, 0.5 pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.4 } }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> rotate y * 30 translate <1.4, 0, 1.6> pigment { rgb <0.3, 0.75, 0.3> } }
torus { 0.6, 0.15 rotate x * 90 translate <-0.2, 0.75, 2.2> pigment { rgb <0.9, 0.8, 0.2> } }
