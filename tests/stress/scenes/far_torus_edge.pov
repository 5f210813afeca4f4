// Item 7b, harder: a thin torus (ratio 1e-2) 1e5 from the origin seen almost edge-on, lit.
#version 3.7;
global_settings { assumed_gamma 1 }
background { color rgb 0 }
#declare P = <1e5, 1e5, 1e5>;
camera { location P + <0, 0.05, -4> look_at P angle 40 }
light_source { P + <2, 5, -6> color rgb 1 }
torus { 1, 0.01 translate P pigment { color rgb 1 } finish { ambient 0.1 diffuse 0.9 } }
