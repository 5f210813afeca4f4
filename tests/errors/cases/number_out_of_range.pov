#version 3.7;
global_settings { max_trace_level 100000 }
