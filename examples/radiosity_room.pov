// Radiosity (docs/radiosity.md): a small room lit by one light; the walls' colours bleed onto
// the white floor, ceiling and objects, and the shadow sides get bounced light. ambient 1 on
// the walls is ignored with radiosity on (#version 3.7); the lamp glows by `emission`.
#version 3.7;
global_settings {
  assumed_gamma 1.0
  radiosity {
    pretrace_start 0.08
    pretrace_end 0.02
    count 60
    nearest_count 5
    error_bound 0.8
    recursion_limit 2
    low_error_factor 0.5
    brightness 1
  }
}
camera { location <0, 1.5, -4.2> look_at <0, 1.2, 0> angle 60 }
light_source { <0.6, 2.6, -0.6> color rgb 0.9 }
#declare Matte = finish { diffuse 0.75 ambient 1 }
box { <-2, 0, -5>, <2, 3, 2> inverse
  texture { pigment { rgb 0.8 } finish { Matte } } }
plane { x, -1.99 pigment { rgb <0.85, 0.15, 0.1> } finish { Matte } }
plane { -x, -1.99 pigment { rgb <0.1, 0.6, 0.2> } finish { Matte } }
sphere { <-0.7, 0.6, 0.5>, 0.6 pigment { rgb 0.9 } finish { Matte } }
box { <-0.4, 0, -0.4>, <0.4, 1.4, 0.4> rotate 25*y translate <0.8, 0, 0.7>
  pigment { rgb <0.9, 0.8, 0.5> } finish { Matte } }
// a glowing panel on the back wall, invisible to the camera's shadow rays (no light source)
box { <-0.5, 1.8, 1.95>, <0.5, 2.4, 2> pigment { rgb <1, 0.9, 0.7> } finish { emission 2 diffuse 0 } no_shadow }
