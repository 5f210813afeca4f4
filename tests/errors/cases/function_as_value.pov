// a function used where a value is expected
#declare F = function { x + y }
sphere { 0, F pigment { rgb 1 } }
