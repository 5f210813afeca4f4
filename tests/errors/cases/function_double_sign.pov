// POV-Ray's function parser wants an operand after a sign
#declare F = function { x * - -y }
