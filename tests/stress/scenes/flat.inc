// Flat colours for speckle counting: every surface shows exactly its pigment (no lights,
// ambient 1, diffuse 0), so a pixel's colour names the surface the camera ray hit.
#macro Flat(C) texture { pigment { color C } finish { ambient 1 diffuse 0 } } #end
global_settings { assumed_gamma 1 }
background { color rgb 0 }
