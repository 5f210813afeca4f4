// Writes the values POV-Ray 3.7 computes for the fractal patterns (mandel, julia, magnet with
// their exponents and exterior/interior types), for tests/unit/texture/fractal_test.cpp. Run
// by make_povray_fractal_values.sh; the output is povray_fractal_values.txt. Every line: the
// configuration's number (the table in fractal_test.cpp), the point, the pattern's value
// (after POV-Ray's frequency step, as a function pattern returns it), 17 decimals. Exterior
// types 7 and 8 exist only in pigments and normals in POV-Ray 3.7.0.10 (its function pattern
// parser stops at 6): examples/patterns_fractal.pov covers them.
#version 3.7;
global_settings { assumed_gamma 1 }

#fopen Out "povray_fractal_values.txt" write
#macro W(V) str(V, 0, 17) #end

#declare F0 = function { pattern { mandel 30 } }
#declare F1 = function { pattern { mandel 25 exponent 3 exterior 6, 0.3 interior 1, 1 } }
#declare F2 = function { pattern { mandel 20 exponent 4 exterior 2, 0.5 interior 4, 2 } }
#declare F3 = function { pattern { mandel 15 exponent 5 exterior 5, 4 interior 6, 0.5 } }
#declare F4 = function { pattern { julia <0.353, 0.288>, 40 interior 5, 2 } }
#declare F5 = function { pattern { julia <-0.75, 0.11>, 30 exponent 3 exterior 3, 1.5 } }
#declare F6 = function { pattern { julia <0.3, -0.5>, 30 exponent 4 interior 2, 1 } }
#declare F7 = function { pattern { julia <0.2, 0.1>, 20 exponent 6 exterior 0, 0.35 } }
#declare F8 = function { pattern { magnet 1 mandel 30 } }
#declare F9 = function { pattern { magnet 2 mandel 25 exterior 4, 1 interior 3, 2 } }
#declare F10 = function { pattern { magnet 1 julia <0.6, 1.1>, 30 interior 6, 0.5 } }
#declare F11 = function { pattern { magnet 2 julia <1.2, 0.3>, 30 exterior 0, 0.7 interior 1, 1 } }

#declare NP = 40;
#declare Pts = array[NP];
#declare S = seed(1217);
#for (I, 0, NP - 1)
  #declare Pts[I] = <rand(S) * 4 - 2, rand(S) * 3 - 1.5, rand(S) * 2 - 1>;
#end
#for (I, 0, NP - 1)
  #write (Out, "0 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F0(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#for (I, 0, NP - 1)
  #write (Out, "1 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F1(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#for (I, 0, NP - 1)
  #write (Out, "2 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F2(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#for (I, 0, NP - 1)
  #write (Out, "3 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F3(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#for (I, 0, NP - 1)
  #write (Out, "4 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F4(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#for (I, 0, NP - 1)
  #write (Out, "5 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F5(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#for (I, 0, NP - 1)
  #write (Out, "6 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F6(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#for (I, 0, NP - 1)
  #write (Out, "7 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F7(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#for (I, 0, NP - 1)
  #write (Out, "8 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F8(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#for (I, 0, NP - 1)
  #write (Out, "9 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F9(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#for (I, 0, NP - 1)
  #write (Out, "10 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F10(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#for (I, 0, NP - 1)
  #write (Out, "11 ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F11(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
#end
#fclose Out
