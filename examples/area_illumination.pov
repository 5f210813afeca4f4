// area_illumination: each lightlet of an area light shades with its own direction (a large
// light close to the objects); an area spotlight (each lightlet its own cone factor) and a
// plain area light.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -9> look_at <0, 0.8, 0> angle 50 }
light_source { <-2, 3, -2> rgb 0.9
  area_light x * 2, y * 2, 3, 3 adaptive 1 area_illumination on
  spotlight point_at <0, 0, 0> radius 35 falloff 50
}
light_source { <3, 1.5, -3> rgb <0.5, 0.5, 0.7>
  area_light x * 3, y * 3, 4, 4 adaptive 1 area_illumination
}
plane { y, 0 pigment { rgb 0.8 } }
sphere { <-0.8, 0.9, 0>, 0.9 pigment { rgb <0.9, 0.4, 0.3> } finish { phong 0.6 specular 0.3 } }
box { <0.6, 0, -0.6>, <1.8, 1.2, 0.6> rotate y * 30 pigment { rgb <0.3, 0.6, 0.9> } }
