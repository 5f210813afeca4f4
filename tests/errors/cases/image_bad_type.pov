// an image file type POV-Ray does not have
sphere { 0, 1 pigment { image_map { webp "truncated.png" } } }
