// lights_merge.pov -- speed bench (issue 20): an area light and a spot light on a glassy merge.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 2.4, -6> look_at <0, 0.8, 0> angle 48 }
background { rgb 0.05 }
light_source { <-4, 7, -5> rgb 0.8 area_light <2, 0, 0>, <0, 0, 2>, 5, 5 adaptive 1 jitter circular orient }
light_source { <4, 6, -3> rgb <1, 0.9, 0.7> spotlight point_at <0, 0.5, 0> radius 12 falloff 20 tightness 10 }
plane { y, 0 pigment { rgb 0.8 } finish { diffuse 0.7 } }
merge {
  sphere { <-0.6, 0.8, 0>, 0.7 }
  sphere { <0.6, 0.8, 0>, 0.7 }
  cylinder { <-0.6, 0.8, 0>, <0.6, 0.8, 0>, 0.45 }
  box { <-0.4, 0, -0.4>, <0.4, 0.5, 0.4> }
  pigment { rgbf <0.7, 0.9, 1, 0.7> } finish { phong 0.7 reflection 0.05 } interior { ior 1.4 }
}
merge {
  cylinder { <-2.5, 0, 1.5>, <-2.5, 1.5, 1.5>, 0.25 }
  sphere { <-2.5, 1.5, 1.5>, 0.4 }
  pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.4 }
}
box { <1.8, 0, 0.8>, <2.8, 1, 1.8> rotate y*20 pigment { rgb <0.3, 0.6, 0.9> } }
