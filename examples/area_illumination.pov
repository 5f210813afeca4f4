// area_illumination.pov -- an area light shaded from each of its points.
// Demonstrates: `area_illumination` (POV-Ray 3.7's full area lighting, which Blender's
// exporter writes for every area lamp): a wide 6 x 1 area light just above a floor and a
// shiny sphere, with fade_distance / fade_power 2, lights each point from each of its 7 x 3
// grid points with their own direction and distance: the floor under the light's ends is lit as
// from those ends, and the sphere shows a row of highlights, one per point. The lamp on the
// right is the same without area_illumination (lit from its centre, one highlight).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -7> look_at <0, 0.4, 0> angle 50 }
background { rgb <0.1, 0.12, 0.15> }

#macro Lamp(X, Full)
  light_source { <X, 1.6, 0> rgb 1.2
    area_light <2.4, 0, 0>, <0, 0, 0.6>, 7, 3
    area_illumination Full
    fade_distance 1 fade_power 2
  }
#end
Lamp(-1.8, on)
Lamp(1.8, off)

plane { y, 0 pigment { rgb <0.8, 0.78, 0.7> } finish { specular 0.3 roughness 0.05 } }

#declare Ball = sphere { <0, 0.5, -0.6>, 0.5
  pigment { rgb <0.3, 0.45, 0.85> } finish { phong 0.9 phong_size 120 specular 0.4 } }
object { Ball translate -1.8 * x }
object { Ball translate 1.8 * x }
