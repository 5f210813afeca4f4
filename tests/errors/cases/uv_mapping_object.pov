// uv_mapping on an object
sphere { 0, 1 uv_mapping pigment { rgb 1 } }
