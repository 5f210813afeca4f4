#version 3.7;
sphere { 0, 1 hollow pigment { rgbt 1 }
  interior { media { samples -3 absorption 1 } } }
