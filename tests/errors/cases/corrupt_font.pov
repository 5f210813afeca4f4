#version 3.7;
text { ttf "corrupt_font.ttf" "Hello" 1, 0 }
