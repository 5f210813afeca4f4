#version 3.7;
media {
  scattering { 7, rgb 0.1 }
}
