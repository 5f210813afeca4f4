#version 3.7;
text { "Hello" 1, 0 }
