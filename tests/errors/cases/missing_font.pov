#version 3.7;
text { ttf "no_such_font.ttf" "Hello" 1, 0 }
