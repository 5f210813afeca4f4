// light_looks_like.pov -- looks_like: a visible lamp at a light's position.
// Demonstrates: looks_like moves its object to the light's location before the object's
// own modifiers, the object casts no shadow (so the light shines through its own bulb),
// and the light_source's later transforms move light and object together; a declared
// light with looks_like reused with a translate.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 1, 0> angle 50 }
background { rgb <0.1, 0.1, 0.15> }

plane { y, 0 pigment { checker rgb 0.8, rgb 0.4 } }
plane { -z, -4 pigment { rgb 0.7 } }

#declare Bulb = sphere { 0, 0.25 pigment { rgb <1, 0.9, 0.6> } finish { ambient 1 diffuse 0 } }
#declare Lamp = light_source { <0, 0, 0> rgb <1, 0.9, 0.7>
  looks_like { Bulb scale <1, 1.4, 1> }
  translate <-1.5, 2, 0>
}
light_source { Lamp }
light_source { Lamp translate <3, 0.5, 1> }
light_source { <0, 6, -6> rgb 0.2 }

cylinder { <0, 0, 0.5>, <0, 1.2, 0.5>, 0.3 pigment { rgb <0.3, 0.6, 1> } }
