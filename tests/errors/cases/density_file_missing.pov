// a df3 file that does not exist
sphere { 0, 1 pigment { density_file df3 "missing.df3" } }
