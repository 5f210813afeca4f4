#version 3.7;
// Writing outside the permitted folders (scene, output, current folder, --allow-write) is refused.
#fopen Log "/povtrace-no-such-dir/refused.txt" write
sphere { 0, 1 pigment { rgb 1 } }
