#version 3.7;
light_source { <0, 5, 0> rgb 1
  area_light x, z, 1, 4 circular
}
