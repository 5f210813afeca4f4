// poly.pov -- algebraic surfaces: quartic, cubic, poly and polynomial.
// Demonstrates: POV-Ray's coefficient order (quartic torus of shapesq.inc), a cubic
// teardrop closed by an intersection, polynomial { N, xyz(i,j,k): c } for a rounded cube
// (with `sturm`, accepted), a poly of order 2, and a glass box with a quartic torus cut
// out of it (refraction through the quartic's surfaces, exact CSG spans).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 3.2, -7> look_at <0, 0.9, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 9, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }

// shapesq.inc's Torus_40_12: major radius sqrt(40), minor sqrt(12)
#declare Torus_40_12 =
 quartic {< 1, 0, 0, 0, 2, 0, 0, 2, 0, -104,
            0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
            1, 0, 0, 2, 0, 56, 0, 0, 0, 0,
            1, 0, -104, 0, 784> }
object { Torus_40_12 scale 0.1 rotate x*60 translate <-2.3, 1.0, 0.3>
         pigment { rgb <0.9, 0.6, 0.2> } finish { phong 0.7 } }

// x^3/2 + x^2 + y^2 + z^2 = 1, cut off where the cubic runs away to -x
intersection {
  cubic {< 0.5, 0, 0, 1, 0, 0, 0, 0, 0, 0,
           0, 0, 1, 0, 0, 0, 0, 1, 0, -1> }
  box { <-1.6, -2, -2>, <2, 2, 2> }
  scale 0.6 rotate y*30 translate <-0.6, 0.8, 1.6>
  pigment { rgb <0.3, 0.5, 0.9> } finish { phong 0.6 }
}

// x^4 + y^4 + z^4 = 1: a rounded cube
polynomial { 4, xyz(4,0,0): 1, xyz(0,4,0): 1, xyz(0,0,4): 1, xyz(0,0,0): -1
  sturm
  scale 0.55 rotate <20, 35, 0> translate <0.9, 0.8, 1.2>
  pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.5 }
}

// poly { 2, ... }: an ellipsoid, x^2 + 2 y^2 + z^2 = 1 (POV-Ray's order: x^2, xy, xz, x,
// y^2, yz, y, z^2, z, 1). Order 5 and above are left out: POV-Ray's Sturm solver loses
// parts of such surfaces (see README), povtrace renders them exactly.
poly { 2, <1, 0, 0, 0, 2, 0, 0, 1, 0, -1>
  scale 0.5 translate <2.6, 0.36, 0.5>
  pigment { rgb <0.8, 0.3, 0.6> } finish { phong 0.5 }
}

// a glass block with a torus tunnel
difference {
  box { <-0.9, 0, -0.5>, <0.9, 1.2, 0.5> }
  object { Torus_40_12 scale 0.09 rotate x*90 translate <0, 0.6, 0> }
  translate <0.3, 0, -1.6>
  pigment { rgbf <0.95, 0.98, 1, 0.9> } finish { phong 0.8 reflection 0.05 }
  interior { ior 1.5 }
}
