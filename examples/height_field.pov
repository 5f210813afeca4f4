// height_field.pov -- height fields.
// Demonstrates: height_field { png "plasma3.png" } (POV-Ray's sample image, found through the
// include path) smooth with water_level, a flat-shaded one, and the first again intersected
// with a glass box.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 3.2, -4.5> look_at <0, 0.2, 0.3> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }

#declare Terrain = height_field { png "plasma3.png" smooth water_level 0.2 translate <-0.5, 0, -0.5> }

object { Terrain scale <2.4, 0.6, 2.4> translate <-1.3, 0, 0.8>
  pigment { gradient y color_map { [0 rgb <0.2, 0.5, 0.2>] [1 rgb 1] } scale 0.6 } finish { phong 0.3 } }

height_field { png "plasma2.png"
  translate <-0.5, 0, -0.5> scale <1.6, 0.4, 1.6> translate <1.4, 0, 1>
  pigment { rgb <0.8, 0.6, 0.4> } }

intersection {
  object { Terrain scale <1.2, 0.5, 1.2> }
  box { <-0.5, -0.2, -0.5>, <0.5, 0.6, 0.5> }
  translate <0.6, 0.2, -1>
  pigment { rgbf <0.9, 1, 0.95, 0.9> } finish { phong 0.8 reflection 0.05 } interior { ior 1.4 }
}
plane { y, -0.2 pigment { checker rgb 0.9, rgb 0.6 } }
