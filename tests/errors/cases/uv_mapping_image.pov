// uv_mapping of an image_map (povtrace's shapes have no uv coordinates yet)
sphere { 0, 1 pigment { uv_mapping image_map { png "truncated.png" } } }
