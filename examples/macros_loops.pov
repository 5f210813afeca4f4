// macros_loops.pov -- building CSG with macros, #while and #for.
// Demonstrates: the scene language as a program. A #macro builds a "tower"
// (a difference: a cylinder with crenellations cut out by boxes placed in a #for
// loop); a #while loop places a spiral of spheres whose colour is computed from
// the loop counter; #if chooses a texture; #declare'd values parameterise it all.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 5, -10> look_at <0, 1.2, 0> angle 45 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-6, 12, -8> rgb 1 }
plane { y, 0 pigment { checker rgb <0.85, 0.9, 0.8>, rgb <0.4, 0.55, 0.35> } }

#declare Teeth = 8;

// A tower of radius R and height H with N crenellations.
#macro Tower(R, H, N, Col)
  difference {
    cylinder { <0, 0, 0>, <0, H, 0>, R }
    cylinder { <0, H - 0.3, 0>, <0, H + 1, 0>, R * 0.75 }
    #for (I, 0, N - 1)
      box { <-0.12, H - 0.25, -R - 0.1>, <0.12, H + 1, 0> rotate y * (I * 360 / N) }
    #end
    pigment { rgb Col }
    finish { phong 0.2 }
  }
#end

object { Tower(0.8, 2.4, Teeth, <0.85, 0.75, 0.6>) translate <-2.8, 0, 1.5> }
object { Tower(0.6, 1.6, 6, <0.75, 0.6, 0.5>) translate <2.8, 0, 1.5> }

// a wall between the towers, with a row of windows cut by a #for loop
difference {
  box { <-2.2, 0, 1.3>, <2.2, 1.4, 1.7> }
  #for (X, -1.6, 1.6, 0.8)
    box { <X - 0.15, 0.5, 1.0>, <X + 0.15, 1.0, 2.0> }
  #end
  pigment { rgb <0.8, 0.7, 0.55> }
}

// a spiral of spheres made with #while; every third one is shiny
#declare K = 0;
#declare Count = 24;
#while (K < Count)
  #declare A = K * 30;
  #declare Rad = 0.6 + K * 0.07;
  sphere { <Rad * cos(radians(A)), 0.15 + K * 0.02, -Rad * sin(radians(A)) - 1.5>, 0.12 + K * 0.006
    pigment { rgb <K / Count, 0.3, 1 - K / Count> }
    #if (mod(K, 3) = 0)
      finish { phong 0.9 phong_size 60 reflection 0.2 }
    #else
      finish { diffuse 0.8 }
    #end
  }
  #declare K = K + 1;
#end
