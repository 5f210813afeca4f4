// a function cannot call itself: its name is bound only after its body
#declare F = function { F(x, y, z) + 1 }
