// Writes the values POV-Ray 3.7 computes for the 27 tilings of the tiling pattern, for
// tests/unit/texture/tiling_test.cpp. Run by make_povray_tiling_values.sh; the output is
// povray_tiling_values.txt. Every line: the tiling number, the point, the pattern's value, 17
// decimals. POV-Ray 3.7.0.10 stops with "Cannot parse input" on `function { pattern { tiling N
// } }`, so the value is read through a pigment function whose colour map is the identity
// (black at 0, white at 1): the red channel, in POV-Ray's single-precision colours.
#version 3.7;
global_settings { assumed_gamma 1 }

#fopen Out "povray_tiling_values.txt" write
#macro W(V) str(V, 0, 17) #end

#declare NP = 60;
#declare S = seed(4711);
#for (T, 1, 27)
  #declare F = function { pigment { tiling T color_map { [0 rgb 0] [1 rgb 1] } } }
  #for (I, 0, NP - 1)
    #declare P = <rand(S) * 14 - 7, rand(S) * 2 - 1, rand(S) * 14 - 7>;
    #write (Out, T, " ", W(P.x), " ", W(P.y), " ", W(P.z), " ", W(F(P.x, P.y, P.z).red), "\n")
  #end
  #undef F
#end
#fclose Out
