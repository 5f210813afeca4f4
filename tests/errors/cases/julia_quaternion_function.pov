// quaternion julia fractals take only sqr and cube
julia_fractal { <0.1, 0.2, 0.3, 0> quaternion sin pigment { rgb 1 } }
