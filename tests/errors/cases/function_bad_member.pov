// a pigment function needs a member after its call
#declare P = function { pigment { rgb 1 } }
#declare G = function { P(x, y, z).weight }
