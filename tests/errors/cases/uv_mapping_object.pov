// uv_mapping on an object after its texture (POV-Ray: "uv_mapping must be specified before texture")
sphere { 0, 1 pigment { rgb 1 } uv_mapping }
