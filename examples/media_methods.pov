// media_methods.pov -- media sampling methods 1 and 2 (random in POV-Ray).
// Demonstrates: the same glowing, absorbing gas (a wood-ring density) sampled three
// ways: left method 1 (random points, extra samples until the chi-square variance test
// with confidence 0.95 and variance 1/256 passes, at most 20), middle method 2 (stratified
// with jitter 0.5, 3 intervals), right method 3 with aa_threshold 0.05 and aa_level 4.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -7> look_at <0, 0, 0> angle 45 }
background { rgb <0.05, 0.05, 0.1> }
light_source { <-5, 5, -5> rgb 1 }
plane { -z, -2 pigment { checker rgb 0.6, rgb 0.3 } }

#declare Gas = density { wood turbulence 0.2 scale 0.3 color_map { [0 rgb 0.1] [0.5 rgb 1] [1 rgb 0.1] } }
#declare M1 = media { method 1 samples 4, 20 confidence 0.95 variance 1/256
                      emission <1, 0.7, 0.3> absorption <0.3, 0.5, 0.8> density { Gas } }
#declare M2 = media { method 2 intervals 3 samples 4 jitter 0.5
                      emission <1, 0.7, 0.3> absorption <0.3, 0.5, 0.8> density { Gas } }
#declare M3 = media { method 3 samples 6 aa_threshold 0.05 aa_level 4
                      emission <1, 0.7, 0.3> absorption <0.3, 0.5, 0.8> density { Gas } }
#macro Ball(X, M)
  sphere { <X, 0, 0>, 1.05
    pigment { rgbt 1 } finish { ambient 0 diffuse 0 }
    interior { media { M } }
    hollow
  }
#end
Ball(-2.2, M1)
Ball(0, M2)
Ball(2.2, M3)
