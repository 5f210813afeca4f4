// a quartic takes exactly 35 coefficients
quartic { <1, 0, 0, 0, 2, 0, 0, 2, 0, -2.5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 1.5, 0, 0, 0, 0, 1, -2.5, 0.9, 7, 8, 9> }
