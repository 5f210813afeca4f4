// sidedness.pov -- nested interiors: which medium is the ray in?
// Demonstrates: the ray's interior list. Left: a glass sphere (ior 1.5) containing
// an air bubble (a sphere with ior 1.0 nested inside it): at the bubble the ray
// goes glass -> air -> glass, so the bubble acts as a diverging lens and shows a
// bright rim of total internal reflection. Right: a glass of water: a glass
// tumbler (difference of cylinders, ior 1.5) filled with water (ior 1.33) that
// overlaps the glass wall; a straw in it looks broken at the water surface.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera { location <0, 2.2, -7> look_at <0, 0.9, 0> angle 45 }
background { rgb <0.7, 0.75, 0.8> }
light_source { <-5, 10, -8> rgb 1 }

plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.85>, rgb <0.2, 0.3, 0.6> scale 0.5 } }
plane { z, 3 pigment { gradient y color_map { [0 rgb <0.9, 0.5, 0.2>] [0.5 rgb <0.95, 0.9, 0.6>] [1 rgb <0.9, 0.5, 0.2>] } scale 0.8 } }

#declare GlassFinish = finish { ambient 0 diffuse 0 phong 0.6 phong_size 120 reflection { 0, 1 fresnel on } conserve_energy }

// glass ball with an air bubble
sphere { <-1.6, 1.1, 0>, 1.1
  pigment { rgbf <1, 1, 1, 1> } finish { GlassFinish } interior { ior 1.5 }
}
sphere { <-1.45, 1.2, -0.2>, 0.5
  pigment { rgbf <1, 1, 1, 1> } finish { GlassFinish } interior { ior 1.0 }
}

// a tumbler: glass wall and base. The tumbler, its water and the straw float 0.01 above
// the floor: a glass base flush with the floor would be a coincident surface, decided
// by rounding noise.
union {
  difference {
    cylinder { <1.5, 0, 0>, <1.5, 2.0, 0>, 0.85 }
    cylinder { <1.5, 0.15, 0>, <1.5, 2.1, 0>, 0.75 }
    pigment { rgbf <1, 1, 1, 1> } finish { GlassFinish } interior { ior 1.5 }
  }
  // the water fills the tumbler up to y = 1.4. It is made slightly larger than the
  // cavity so that it overlaps the glass wall instead of sharing a surface with it:
  // coincident surfaces would be decided by rounding noise. In the overlap the ray's
  // interior list handles the glass -> water step (eta = 1.5/1.33), and leaving the
  // glass's inner wall while inside the water changes nothing (eta = 1).
  cylinder { <1.5, 0.14, 0>, <1.5, 1.4, 0>, 0.76
    pigment { rgbf <0.9, 0.95, 1, 1> } finish { GlassFinish } interior { ior 1.33 }
  }
  // the straw, leaning in the water
  cylinder { <1.2, 0.2, 0.3>, <2.1, 2.6, -0.3>, 0.06 pigment { rgb <0.9, 0.1, 0.1> } }
  translate y*0.01
}
