#version 3.7;
#fopen Data "no_such_data_file.txt" read
sphere { 0, 1 pigment { rgb 1 } }
