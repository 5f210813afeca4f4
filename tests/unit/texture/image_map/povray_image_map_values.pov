// Writes what POV-Ray 3.7 computes for image_map pigments and image_pattern at chosen points
// (image_map_test.cpp): run by make_povray_values.sh in this folder. Each line: the case
// number, the point, then red green blue filter transmit (image_map) or the value (pattern).
#version 3.7;
global_settings { assumed_gamma 1 }
#fopen Out "povray_values.txt" write
#macro W(V) str(V, 0, 9) #end
#declare S = seed(7);
#declare NP = 40;
#declare Pts = array[NP];
#for (I, 0, NP - 1)
  #declare Pts[I] = <rand(S) * 3.4 - 1.2, rand(S) * 3.4 - 1.2, rand(S) * 3.4 - 1.2>;
#end
#declare Pts[0] = <0.3, 0.7, 0.2>;
#declare Pts[1] = <0, 0, 0.5>;
#declare Pts[2] = <1, 1, 0.5>;
#declare Pts[3] = <0.125, 0.5, -0.25>;
#macro Case(N, F)
  #for (I, 0, NP - 1)
    #local C = F(Pts[I].x, Pts[I].y, Pts[I].z);
    #write (Out, str(N, 0, 0), " ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ",
            W(C.red), " ", W(C.green), " ", W(C.blue), " ", W(C.filter), " ", W(C.transmit), "\n")
  #end
#end
#macro PatCase(N, F)
  #for (I, 0, NP - 1)
    #write (Out, str(N, 0, 0), " ", W(Pts[I].x), " ", W(Pts[I].y), " ", W(Pts[I].z), " ", W(F(Pts[I].x, Pts[I].y, Pts[I].z)), "\n")
  #end
#end
// Cases 0-31: rgba.png, interpolate none/2/3/4 x map_type 0/1/2/5 x once off/on.
#declare K = 0;
#for (O, 0, 1)
  #for (M, 0, 3)
    #declare MT = array[4] { 0, 1, 2, 5 }
    #for (IP, 0, 3)
      #declare IT = array[4] { 0, 2, 3, 4 }
      #declare F = function { pigment { image_map { png "rgba.png" gamma 1.0 map_type MT[M]
        #if (IT[IP] > 0) interpolate IT[IP] #end #if (O) once #end } } }
      Case(K, F)
      #undef F
      #declare K = K + 1;
    #end
  #end
#end
// 32-35: rgba.exr (premultiplied), interpolate none/2/3/4.
#declare F = function { pigment { image_map { exr "rgba.exr" } } }
Case(32, F)
#undef F
#declare F = function { pigment { image_map { exr "rgba.exr" interpolate 2 } } }
Case(33, F)
#undef F
#declare F = function { pigment { image_map { exr "rgba.exr" interpolate 3 } } }
Case(34, F)
#undef F
#declare F = function { pigment { image_map { exr "rgba.exr" interpolate 4 } } }
Case(35, F)
#undef F
// 36-39: indexed.png: plain, filter/transmit per index, all, interpolated.
#declare F = function { pigment { image_map { png "indexed.png" gamma 1.0 } } }
Case(36, F)
#undef F
#declare F = function { pigment { image_map { png "indexed.png" gamma 1.0 filter 1, 0.5 transmit 2, 0.7 filter 3, 0.25 } } }
Case(37, F)
#undef F
#declare F = function { pigment { image_map { png "indexed.png" gamma 1.0 filter all 0.3 transmit all 0.2 } } }
Case(38, F)
#undef F
#declare F = function { pigment { image_map { png "indexed.png" gamma 1.0 interpolate 2 transmit 3, 0.6 } } }
Case(39, F)
#undef F
// 40-42: rgb.png with filter all / transmit all; sRGB default gamma.
#declare F = function { pigment { image_map { png "rgb.png" gamma 1.0 filter all 0.4 transmit all 0.1 } } }
Case(40, F)
#undef F
#declare F = function { pigment { image_map { png "rgb.png" } } }
Case(41, F)
#undef F
#declare F = function { pigment { image_map { png "rgba.png" interpolate 2 } } }
Case(42, F)
#undef F
// 43-45: indexed.gif (global colour table, transparent index 2).
#declare F = function { pigment { image_map { gif "indexed.gif" gamma 1.0 } } }
Case(43, F)
#undef F
#declare F = function { pigment { image_map { gif "indexed.gif" gamma 1.0 filter 0, 0.4 transmit 1, 0.3 interpolate 2 } } }
Case(44, F)
#undef F
#declare F = function { pigment { image_map { gif "indexed.gif" } } }
Case(45, F)
#undef F
// 50-57: image_pattern.
#declare F = function { pattern { image_pattern { png "rgba.png" gamma 1.0 } } }
PatCase(50, F)
#undef F
#declare F = function { pattern { image_pattern { png "rgba.png" gamma 1.0 use_alpha } } }
PatCase(51, F)
#undef F
#declare F = function { pattern { image_pattern { png "rgb.png" gamma 1.0 use_alpha } } }
PatCase(52, F)
#undef F
#declare F = function { pattern { image_pattern { png "rgba.png" gamma 1.0 interpolate 2 } } }
PatCase(53, F)
#undef F
#declare F = function { pattern { image_pattern { png "indexed.png" gamma 1.0 } } }
PatCase(54, F)
#undef F
#declare F = function { pattern { image_pattern { png "indexed.png" gamma 1.0 use_index } } }
PatCase(55, F)
#undef F
#declare F = function { pattern { image_pattern { png "indexed.png" gamma 1.0 use_alpha } } }
PatCase(56, F)
#undef F
#declare F = function { pattern { image_pattern { png "rgba.png" gamma 1.0 map_type 1 interpolate 4 once } } }
PatCase(57, F)
#undef F
#fclose Out
camera { location <0, 0, -1> look_at 0 }
