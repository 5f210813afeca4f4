// media_spot_shaft.pov -- atmospheric media: a spotlight beam in scattering air.
// Demonstrates: top-level media{} with isotropic scattering; the spotlight's cone is a
// lit interval along each ray (only there are light samples taken), the sphere in the
// beam casts a shadow into the shaft (shadow rays from the media samples), a dim point
// light fills the room; the scene sits inside hollow-free space (camera outside every
// solid), as POV-Ray's hollow rule needs.
// Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.2, -6> look_at <0, 1.1, 0> angle 50 }
light_source { <0, 5, 0> rgb 3 spotlight point_at <0.5, 0, 0> radius 12 falloff 18 tightness 2 }
light_source { <-4, 4, -6> rgb 0.3 media_interaction off }

plane { y, 0 pigment { rgb 0.7 } }
box { <-6, -1, 2>, <6, 8, 2.5> pigment { rgb <0.6, 0.6, 0.8> } }
sphere { <0.4, 1.9, 0.1>, 0.35 pigment { rgb <1, 0.3, 0.2> } }

media { scattering { 1, 0.06 } }
