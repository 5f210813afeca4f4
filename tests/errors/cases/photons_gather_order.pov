camera { location -5*z look_at 0 }
global_settings { photons { spacing 0.1 gather 50, 20 } }
sphere { 0, 1 pigment { rgb 1 } }
