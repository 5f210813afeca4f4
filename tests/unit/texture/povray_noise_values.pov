// Writes values POV-Ray 3.7 itself computes for noise, turbulence, DNoise (through the
// turbulence warp), the cell hash with the pattern random numbers (cells) and the wave tables
// (ripples, waves), for tests/unit/texture/noise_test.cpp. Run by make_povray_noise_values.sh;
// the output is povray_noise_values.txt. Every line: a tag, its parameters, the point, the
// value POV-Ray returned (printed with 17 decimals).
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1 }   // noise_generator 2 and number_of_waves 10 (defaults)


#fopen Out "povray_noise_values.txt" write

#macro W(V) str(V, 0, 17) #end
#macro WP(P) concat(W(P.x), " ", W(P.y), " ", W(P.z)) #end

// The points: a few chosen ones (lattice points, both sides of zero, just below integers,
// far from the origin), then pseudo-random ones in [-30,30]^3 and [-3,3]^3.
#declare NP = 0;
#declare Pts = array[200];
#macro AddP(P) #declare Pts[NP] = P; #declare NP = NP + 1; #end
AddP(<0.3, 0.7, 1.1>)
AddP(<0, 0, 0>)
AddP(<1, 2, 3>)
AddP(<-1, -2, -3>)
AddP(<-0.5, 0.25, -0.75>)
AddP(<-1e-11, 2e-11, -3e-11>)
AddP(<0.9999999999, -0.9999999999, 1.0000000001>)
AddP(<1234.5678, -987.654, 4321.123>)
AddP(<-20000.25, 15000.5, 99999.75>)
AddP(<4096.3, -4096.3, 8192.7>)
AddP(<12.5, -7.25, 3.125>)
#declare S = seed(20240611);
#while (NP < 120)
  AddP(<rand(S)*60-30, rand(S)*60-30, rand(S)*60-30>)
#end
#while (NP < 160)
  AddP(<rand(S)*6-3, rand(S)*6-3, rand(S)*6-3>)
#end

// 1. Noise for generators 1, 2, 3 (f_noise_generator), and f_noise3d with the global generator.
#for (I, 0, NP - 1)
  #for (G, 1, 3)
    #write (Out, "noise ", str(G, 0, 0), " ", WP(Pts[I]), " ", W(f_noise_generator(Pts[I].x, Pts[I].y, Pts[I].z, G)), "\n")
  #end
  #write (Out, "noise3d 2 ", WP(Pts[I]), " ", W(f_noise3d(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end

// 2. Bozo (the Noise of a pattern, per-pattern noise_generator).
#for (G, 1, 3)
  #declare F = function { pattern { bozo noise_generator G } }
  #for (I, 0, 59)
    #write (Out, "bozo ", str(G, 0, 0), " ", WP(Pts[I]), " ", W(F(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
  #end
  #undef F
#end

// Turbulence parameter sets: octaves, omega, lambda.
#declare NT = 6;
#declare TO = array[NT] { 1, 6, 3, 10, 4, 2 }
#declare TW = array[NT] { 0.5, 0.5, 0.7, 0.6, 0.25, 1.3 }
#declare TL = array[NT] { 2.0, 2.0, 2.3, 1.7, 3.0, 0.6 }

// 3. Turbulence: marble with turbulence 1, ramp_wave, frequency 0 gives x + Turbulence(P)
//    (then, if negative, minus its floor).
#for (G, 1, 3)
  #for (T, 0, NT - 1)
    #declare F = function { pattern { marble turbulence 1 octaves TO[T] omega TW[T] lambda TL[T] noise_generator G ramp_wave frequency 0 } }
    #for (I, 0, 39)
      #write (Out, "turb ", str(G, 0, 0), " ", str(TO[T], 0, 0), " ", W(TW[T]), " ", W(TL[T]), " ", WP(Pts[I]), " ", W(F(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
    #end
    #undef F
  #end
#end

// 4. DNoise / DTurbulence: gradient <axis> with turbulence 0.125, frequency 0 gives the
//    fractional part of P.axis + 0.125 * DTurbulence(P).axis.
#for (T, 0, NT - 1)
  #for (A, 0, 2)
    #switch (A)
      #case (0) #declare F = function { pattern { gradient x turbulence 0.125 octaves TO[T] omega TW[T] lambda TL[T] frequency 0 } } #break
      #case (1) #declare F = function { pattern { gradient y turbulence 0.125 octaves TO[T] omega TW[T] lambda TL[T] frequency 0 } } #break
      #case (2) #declare F = function { pattern { gradient z turbulence 0.125 octaves TO[T] omega TW[T] lambda TL[T] frequency 0 } } #break
    #end
    #for (I, 0, 39)
      #write (Out, "dturb ", str(A, 0, 0), " ", str(TO[T], 0, 0), " ", W(TW[T]), " ", W(TL[T]), " ", WP(Pts[I]), " ", W(F(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
    #end
    #undef F
  #end
#end

// 5. Cells: PatternRands(Hash3d(floor(P + 1e-10))).
#declare F = function { pattern { cells } }
#for (I, 0, NP - 1)
  #write (Out, "cells ", WP(Pts[I]), " ", W(F(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#undef F

// 6. Ripples and waves (10 waves), frequency 1 and 2.3 (the pattern applies it twice), phase 0 and 0.3.
#declare F1 = function { pattern { ripples } }
#declare F2 = function { pattern { waves } }
#declare F3 = function { pattern { ripples frequency 2.3 phase 0.3 } }
#declare F4 = function { pattern { waves frequency 2.3 phase 0.3 } }
#for (I, 0, 59)
  #write (Out, "ripples 1 0 ", WP(Pts[I]), " ", W(F1(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
  #write (Out, "waves 1 0 ", WP(Pts[I]), " ", W(F2(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
  #write (Out, "ripples 2.3 0.3 ", WP(Pts[I]), " ", W(F3(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
  #write (Out, "waves 2.3 0.3 ", WP(Pts[I]), " ", W(F4(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end

#fclose Out

camera { location <0, 0, -1> look_at 0 }
