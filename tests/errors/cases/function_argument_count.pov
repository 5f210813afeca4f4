// a user function called with the wrong number of arguments
#declare F = function(a, b) { a + b }
#declare G = function { F(x, y, z) }
