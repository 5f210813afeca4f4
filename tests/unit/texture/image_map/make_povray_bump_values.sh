#!/bin/sh
# Renders one pixel per sample point of a plane with a bump_map (rgb.png, gamma 1.0) lit by a
# parallel light, with POV-Ray 3.7, and writes the diffuse brightness (= N.L, the perturbed
# normal N, normalised) to povray_bump_values.txt, read by image_map_test.cpp:
#   tests/unit/texture/image_map/make_povray_bump_values.sh
# Each line: plane (z: normal +z, light towards <1000,500,2000>; y: normal +y, light towards
# <700,1000,-300>), the point's two coordinates in the plane, bump_size, interpolate, value.
set -e
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$here/rgb.png" "$tmp/"
: > "$here/povray_bump_values.txt"
for plane in z y; do
  for pt in "0.3 0.7" "0.1 0.1" "0.55 0.45" "0.8 0.25" "0.05 0.5" "0.62 0.83" "0.95 0.9" "0.4 0.05"; do
    for bs in 1.0 0.3 -2.0; do
      for ip in 0 2; do
        set -- $pt
        interp=""
        [ "$ip" != 0 ] && interp="interpolate $ip"
        bump="normal { bump_map { png \"rgb.png\" gamma 1.0 bump_size $bs $interp } }"
        if [ $plane = z ]; then
          cam="camera { orthographic location <$1, $2, 1> look_at <$1, $2, 0> right 0.0001*x up 0.0001*y }"
          light="light_source { <$1 + 1000, $2 + 500, 2000> color rgb 1 parallel point_at <$1, $2, 0> }"
          obj="plane { z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } $bump }"
        else
          cam="camera { orthographic location <$1, 1, $2> look_at <$1, 0, $2> right 0.0001*x up 0.0001*z }"
          light="light_source { <$1 + 700, 1000, $2 - 300> color rgb 1 parallel point_at <$1, 0, $2> }"
          obj="plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } $bump }"
        fi
        printf '#version 3.7;\nglobal_settings { assumed_gamma 1 }\n%s\n%s\n%s\n' "$cam" "$light" "$obj" > "$tmp/s.pov"
        (cd "$tmp" && povray +Is.pov +Oo.exr +FE +W1 +H1 -A -D -GA File_Gamma=1.0 >log 2>&1) || { cat "$tmp/log"; exit 1; }
        v=$(oiiotool --dumpdata "$tmp/o.exr" | awk -F: '/Pixel/ {split($2, c, " "); print c[1]}')
        echo "$plane $1 $2 $bs $ip $v" >> "$here/povray_bump_values.txt"
      done
    done
  done
done
wc -l "$here/povray_bump_values.txt"
