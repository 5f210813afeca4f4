// a uv-mapped image_map reads its file like any other (a truncated PNG is an error)
sphere { 0, 1 pigment { uv_mapping image_map { png "truncated.png" } } }
