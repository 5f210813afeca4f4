// a df3 file whose data fits no voxel width (3 bytes for 2x2x2 voxels)
sphere { 0, 1 pigment { density_file df3 "df3_bad_size" interpolate 1 } }
