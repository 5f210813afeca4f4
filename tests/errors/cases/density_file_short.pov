// a df3 file shorter than its 6-byte header
sphere { 0, 1 pigment { density_file df3 "df3_short.df3" } }
