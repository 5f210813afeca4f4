#version 3.7;
global_settings { photons { spacing 0.1 load_file "no_such_photon_map.ph" } }
