// macro_reference.pov -- macro parameters passed by reference, and a float followed
// by a vector without a comma.
// Demonstrates: a macro that changes the identifier it is given (Turn_Me re-declares its
// Stuff parameter, as POV-Ray's sample language/macros/macro2.pov does), a counter
// incremented through a parameter, an expression argument that is passed by value (the
// caller's identifier stays as it was), and cones written `<...>, r1 <...>, r2`: after a
// complete float, '<' starts the next vector (it compares only inside parentheses).
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -11> look_at <0, 0.9, 0> angle 40 }
background { rgb <0.55, 0.65, 0.8> }
light_source { <-5, 10, -7> rgb 1 }
plane { y, 0 pigment { checker rgb 0.85, rgb 0.45 } }

#macro Turn_Me(Stuff, Degrees, Axis)
  #declare Stuff = object { Stuff rotate Axis * Degrees }
#end
#macro Count(N) #declare N = N + 1; #end
#macro Grow(S) #declare S = S * 3; #end

#declare Thing = cone { <0, 0, 0>, 0.6 <0, 1.5, 0> 0 }   // no comma after 0.6
#declare Placed = 0;
#declare Size = 0.3;

object { Thing pigment { rgb <1, 0.2, 0.1> } translate <-3, 0.6, 0> }
Count(Placed)
Turn_Me(Thing, -90, x)
object { Thing pigment { rgb <0.1, 0.9, 0.9> } translate <-1, 0.6, 0> }
Count(Placed)
Turn_Me(Thing, -90, y)
object { Thing pigment { rgb <1, 0.9, 0.1> } translate <1, 0.6, 0> }
Count(Placed)

Grow(Size + 0)     // an expression: passed by value, Size stays 0.3
#declare Balls = Size;
Grow(Size)         // a lone identifier: Size becomes 0.9
// Placed is 3: three spheres; the small ones have radius Balls, the big one Size
#for (I, 0, Placed - 1)
  sphere { <3, Balls, -1.2 + I * 0.8>, Balls pigment { rgb <0.3, 0.4, 1> } }
#end
sphere { <3.2, Size, 1.6>, Size pigment { rgb <0.9, 0.3, 0.9> } finish { phong 0.6 } }
cone { <-4.5, 0, 2.5>, 1 <-4.5, 2.5, 2.5>, 0.2 pigment { rgb <0.4, 0.8, 0.3> } }
