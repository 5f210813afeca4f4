// an image_map whose PNG file ends after 200 bytes
sphere { 0, 1 pigment { image_map { png "truncated.png" } } }
