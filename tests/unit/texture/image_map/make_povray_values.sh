#!/bin/sh
# Regenerates the images and povray_values.txt (read by image_map_test.cpp) with POV-Ray 3.7:
#   tests/unit/texture/image_map/make_povray_values.sh
set -e
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
./make_images.sh
log=$(mktemp)
trap 'rm -f "$log"' EXIT
povray +Ipovray_image_map_values.pov +O/dev/null -F +W8 +H8 -D -GA >"$log" 2>&1 || { cat "$log"; exit 1; }
wc -l povray_values.txt
