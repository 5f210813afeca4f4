// flat_shapes.pov -- flat and faceted primitives.
// Demonstrates: disc (with and without a hole), polygon (a star, and a square with
// a square hole: two closed sub-polygons), triangle, smooth_triangle (interpolated
// normals give curved-looking shading on a flat triangle) and a mesh { } of
// triangles (a little pyramid).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 1.0, 0> angle 55 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-4, 8, -8> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

disc { <-2.8, 1.4, 0.5>, <0.3, 0.2, -1>, 0.8 pigment { rgb <0.9, 0.3, 0.2> } }
disc { <-2.8, 0.01, -1.5>, y, 0.7, 0.35 pigment { rgb <0.2, 0.3, 0.9> } }

// a five-pointed star in the xy plane (10 points + closing point)
polygon { 11,
  #for (I, 0, 10)
    #declare R = (mod(I, 2) = 0 ? 0.9 : 0.38);
    <R * sin(radians(I * 36)), R * cos(radians(I * 36))>
    #if (I < 10) , #end
  #end
  pigment { rgb <0.95, 0.8, 0.2> }
  rotate y*-15
  translate <-0.9, 1.5, 0.8>
}
// a square frame: outer square and inner square in one polygon
polygon { 10,
  <-0.6, -0.6>, <0.6, -0.6>, <0.6, 0.6>, <-0.6, 0.6>, <-0.6, -0.6>,
  <-0.3, -0.3>, <0.3, -0.3>, <0.3, 0.3>, <-0.3, 0.3>, <-0.3, -0.3>
  pigment { rgb <0.3, 0.7, 0.3> }
  rotate <20, 20, 0>
  translate <0.9, 1.6, 1.2>
}

triangle { <1.8, 0, -1.2>, <3.0, 0, -0.6>, <2.4, 1.4, -0.9> pigment { rgb <0.8, 0.4, 0.9> } }
smooth_triangle {
  <0.2, 0.1, -1.8>, <-0.6, -0.3, -0.8>,
  <1.4, 0.1, -1.6>, < 0.6, -0.3, -0.8>,
  <0.8, 1.2, -1.2>, < 0.0, 0.6, -0.8>
  pigment { rgb <0.9, 0.6, 0.3> }
  finish { phong 0.8 }
}
// a four-sided pyramid as a mesh
mesh {
  triangle { <-0.5, 0, -0.5>, < 0.5, 0, -0.5>, <0, 0.9, 0> }
  triangle { < 0.5, 0, -0.5>, < 0.5, 0,  0.5>, <0, 0.9, 0> }
  triangle { < 0.5, 0,  0.5>, <-0.5, 0,  0.5>, <0, 0.9, 0> }
  triangle { <-0.5, 0,  0.5>, <-0.5, 0, -0.5>, <0, 0.9, 0> }
  pigment { rgb <0.95, 0.95, 0.9> }
  rotate y*25
  translate <2.9, 0, 1.6>
}
