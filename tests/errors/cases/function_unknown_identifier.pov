// an identifier inside a function that names nothing
#declare F = function { x * y + Radius }
