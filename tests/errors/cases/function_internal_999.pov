// an internal function number POV-Ray does not have
#declare F = function { internal(999) }
