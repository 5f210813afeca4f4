// the slice vector needs a t component
julia_fractal { <0.1, 0.2, 0.3, 0> slice <1, 0, 0, 0>, 0 }
