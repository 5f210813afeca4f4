#version 3.7;
media { samples 5, 2 }
