// an image_map whose file does not exist
sphere { 0, 1 pigment { image_map { png "no_such_image.png" map_type 1 } } }
