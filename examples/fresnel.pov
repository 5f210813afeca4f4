// fresnel.pov -- Fresnel reflection on dielectrics.
// Demonstrates: reflection { 0, 1 fresnel on } with interior { ior } on a water
// surface and on glass spheres. The water is almost transparent looking down near
// the camera (the pool floor shows through) and turns into a mirror towards the
// horizon (grazing angles); the glass spheres reflect most at their rims.
// conserve_energy keeps reflection + transmission <= 1.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 2.0, -6> look_at <0, 0.3, 2> angle 60 }
background { rgb <0.35, 0.5, 0.8> }
light_source { <-10, 15, 10> rgb 1 }

// pool floor under the water
plane { y, -1.0 pigment { checker rgb <0.9, 0.85, 0.6>, rgb <0.2, 0.4, 0.5> } }

// water: a thick slab, its top at y = 0
box { <-100, -1.5, -100>, <100, 0, 100>
  pigment { rgbf <0.9, 0.97, 1.0, 1.0> }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
  interior { ior 1.33 }
}

// a distant wall gives the water something to reflect
box { <-30, 0, 30>, <30, 6, 31> pigment { gradient x color_map { [0 rgb <0.9, 0.3, 0.2>] [0.5 rgb <0.95, 0.8, 0.2>] [1 rgb <0.9, 0.3, 0.2>] } scale 8 } }

// glass spheres floating above the water
#declare GlassTex = texture {
  pigment { rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy phong 0.8 phong_size 120 }
}
sphere { <-1.6, 0.9, 2>, 0.8 texture { GlassTex } interior { ior 1.5 } }
sphere { < 1.6, 0.9, 2>, 0.8 texture { GlassTex } interior { ior 1.5 } }
