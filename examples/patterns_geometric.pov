// patterns_geometric.pov -- list patterns and the geometric ones: checker, brick (brick_size,
// mortar), hexagon, square, triangular, cubic, quilted (control0/1), boxed, spherical,
// cylindrical, planar. Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.4, 0.5> angle 52 }
background { rgb <0.3, 0.35, 0.45> }
light_source { <-6, 10, -8> rgb 1 }
plane { y, 0 pigment { hexagon rgb <0.8, 0.3, 0.2>, rgb 0.9, rgb <0.2, 0.4, 0.7> scale 0.5 } }
#declare Map = color_map { [0 rgb <0.1, 0.2, 0.5>] [1 rgb <1, 0.9, 0.6>] }
#macro Box(X, Z, P) box { <X - 0.6, 0, Z - 0.6>, <X + 0.6, 1.2, Z + 0.6> pigment { P } } #end
Box(-3.2, 1.8, pigment { checker rgb 1, rgb <0.8, 0.1, 0.1> scale 0.3 })
Box(-1.6, 1.8, pigment { brick rgb 0.8, rgb <0.6, 0.2, 0.1> brick_size <0.4, 0.15, 0.25> mortar 0.03 })
Box( 0.0, 1.8, pigment { square rgb <1, 0, 0>, rgb <0, 1, 0>, rgb <0, 0, 1>, rgb 1 scale 0.3 })
Box( 1.6, 1.8, pigment { triangular scale 0.25 })
Box( 3.2, 1.8, pigment { cubic translate <-3.2, -0.6, -1.8> })
Box(-3.2, -0.6, pigment { quilted control0 0.2 control1 0.9 color_map { Map } scale 0.4 })
Box(-1.6, -0.6, pigment { boxed color_map { Map } scale 0.5 translate <-1.6, 0.6, -0.6> })
Box( 0.0, -0.6, pigment { spherical color_map { Map } scale 0.8 translate <0, 0.6, -0.6> })
Box( 1.6, -0.6, pigment { cylindrical color_map { Map } scale 0.7 translate <1.6, 0, -0.6> })
Box( 3.2, -0.6, pigment { planar color_map { Map } scale 0.5 translate 0.6*y })
