// text.pov -- TrueType text: text { ttf "file" | internal N, "string", depth, <offset> }.
// Demonstrates: the four fonts POV-Ray ships, found through the include path (timrom.ttf by
// name, cyrvetic and crystal as internal 2 and 3, povlogo.ttf), kerning ("AV", "Wa"),
// curved glyph walls seen at an angle, a per-character offset, a deep extrusion, text
// engraved into glass (difference), and text in a merge/intersection.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <2.2, 3.4, -6.4> look_at <2.2, 0.6, 0> angle 60 }
background { rgb <0.55, 0.65, 0.8> }
light_source { <-6, 10, -8> rgb 1 }
light_source { <6, 5, -4> rgb 0.35 shadowless }
plane { y, 0 pigment { checker rgb 0.85, rgb 0.55 } }

// kerned serif text standing on the floor, turned so the curved walls show
text { ttf "timrom.ttf" "AVWay, Go!" 0.25, 0
  pigment { rgb <1, 0.55, 0.15> } finish { phong 0.6 specular 0.2 }
  rotate <0, -12, 0> translate <-0.6, 0, 1.6> }

// sans serif with an offset between characters, deep extrusion
text { internal 2 "Oqg@8" 0.8, <0.08, 0.02, 0>
  pigment { rgb <0.25, 0.75, 0.35> } finish { phong 0.4 }
  scale 0.8 rotate <0, 25, 0> translate <3.6, 0.01, 1.0> }

// the POV-Ray logo font and crystal, lying on the floor
text { ttf "povlogo.ttf" "P" 0.1, 0 pigment { rgb <0.3, 0.4, 1> }
  rotate <90, 0, 0> scale 1.2 translate <-1.2, 0.1, -1.0> }
text { internal 3 "crystal" 0.15, 0 pigment { rgb <0.9, 0.2, 0.6> }
  rotate <90, 0, 0> scale 0.6 translate <3.4, 0.15, -1.6> }

// engraved glass slab: text cut halfway into a box
difference {
  box { <-0.1, -0.15, 0>, <3.0, 0.85, 0.3> }
  text { ttf "timrom.ttf" "Glass" 0.2, 0 translate <0.05, 0, -0.05> }
  pigment { rgbf <0.92, 0.96, 1, 0.9> } finish { reflection 0.08 phong 0.8 }
  interior { ior 1.5 }
  rotate <0, 10, 0> translate <0.1, 0.151, -0.8>
}

// text intersected with a sphere: only the part of the glyphs inside it remains
intersection {
  text { internal 1 "XO" 1.0, 0 translate <-0.7, -0.35, -0.5> }
  sphere { 0, 0.62 }
  pigment { rgb <0.95, 0.9, 0.3> } finish { phong 0.7 }
  translate <5.2, 0.7, -0.2>
}
