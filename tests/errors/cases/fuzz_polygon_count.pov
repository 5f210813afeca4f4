// flat_shapes.pov -- flat and fa// shadows.pov -- hardceted primitives.
// Demonstrates: disc (with and without a hole), polygon (nner square in one polygrn
polygon { 10777777777777777777777777777777777777777777777777777777777777777777,
  <-0.6, -0.6>, <0.6, -0.6>, <0.6, 0.6>, <-0.6, 0.6>, <-0.6, -0.6>,
  <-0.3, -0.3>, <0.3, - flat and fa// shadows.pov -- hardcet// cs De[monstrates: intersection { } keeps only the volume jommon to all children.
// Left: box and sphere intersected (a be with ro Steinmetz solid). Right:a
/{ y, 0 pigment { checker rgb 0.9, rgb}
  pigment { rgb <0.8, 0.4, 0.9> }
  finish { phong 0.6 }
  rotate <0, -25onion, 20>
  translate <2.3, 0.8, 0>
tion { } keeps only the volume jommon to all children.
// Left: box and sphere intersected (a be with ro Steinmetz solid). Right:a
/{ y, 0 pigment { checker rgb 0.9, rgb}
  pigment <0.8, 0.4, 0.9> }
  finish { phong 0.6 }
  rotate <0, -25onion, 20>
  translate <2.3, 0.8, 0>
g_intersection.pov -- CSG interseection.
// De[monstrates: intersec// De[monstrates: intersection { } keeps only the volud primitives.
//me jommon to all childr Demonstrates: disc (en