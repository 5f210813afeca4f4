// Item 7a: a torus with minor/major ratio 1e-3 seen from 1e4 major radii; the view is
// zoomed onto the front of the tube so it is about 20 pixels thick.
#version 3.7;
#include "flat.inc"
camera { location <0, 2000, -10000> look_at <0, 0, -1> angle 0.00012 }
torus { 1, 0.001 Flat(rgb 1) }
