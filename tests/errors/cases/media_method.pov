#version 3.7;
media { method 4 emission 0.1 }
