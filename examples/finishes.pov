// finishes.pov -- the finish model, one sphere per parameter.
// Demonstrates (back row, left to right): ambient only, emission, diffuse with
// brilliance 5, phong highlights (phong_size 10 and 200). Front row: specular with
// roughness 0.1 and 0.005, metallic phong on gold, reflection with falloff/exponent,
// and metallic reflection (reflection { ... metallic }) tinting the mirror image.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 5.5, -8.5> look_at <0, 0.5, 0.6> angle 50 }
background { rgb <0.35, 0.4, 0.5> }
light_source { <-6, 10, -8> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.4 } }

#declare C = rgb <0.8, 0.35, 0.2>;
#declare Gold = rgb <0.95, 0.7, 0.25>;
// back row
sphere { <-3.0, 0.6, 2.0>, 0.6 pigment { C } finish { ambient 1 diffuse 0 } }
sphere { <-1.5, 0.6, 2.0>, 0.6 pigment { C } finish { emission 0.6 ambient 0 diffuse 0.4 } }
sphere { < 0.0, 0.6, 2.0>, 0.6 pigment { C } finish { diffuse 0.9 brilliance 5 } }
sphere { < 1.5, 0.6, 2.0>, 0.6 pigment { C } finish { phong 0.9 phong_size 10 } }
sphere { < 3.0, 0.6, 2.0>, 0.6 pigment { C } finish { phong 0.9 phong_size 200 } }
// front row
sphere { <-2.25, 0.6, -0.6>, 0.6 pigment { C } finish { specular 0.8 roughness 0.1 } }
sphere { <-0.75, 0.6, -0.6>, 0.6 pigment { C } finish { specular 0.9 roughness 0.005 } }
sphere { < 0.75, 0.6, -0.6>, 0.6 pigment { Gold } finish { ambient 0.05 diffuse 0.5 phong 1 phong_size 30 metallic } }
sphere { < 2.25, 0.6, -0.6>, 0.6 pigment { Gold }
  finish { ambient 0.02 diffuse 0.3 reflection { 0.1, 0.9 falloff 2 exponent 1.5 metallic 1 } } }
