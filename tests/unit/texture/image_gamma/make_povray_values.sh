#!/bin/sh
# Makes the test images and renders each through an image_map with POV-Ray 3.7, writing the
# linear value POV-Ray gives each pixel to povray_values.txt (read by image_gamma_test.cpp):
#   tests/unit/texture/image_gamma/make_povray_values.sh
# Each line: file, the image's gamma keyword value (- for none), the scene's assumed_gamma,
# the two pixels' values. POV-Ray writes a half-float EXR with File_Gamma=1.0 (linear light).
set -e
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
python3 make_images.py
for e in png tga tif bmp jpg exr hdr; do
    [ "$e" = png ] && out=oiio.png || out=grey.$e
    extra=""
    [ "$e" = exr ] && extra="-d half"
    [ "$e" = jpg ] && extra="--attrib jpeg:subsampling 4:4:4 --compression jpeg:100"
    oiiotool grey.ppm $extra -o "$out" >/dev/null
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: > povray_values.txt
render() {  # file gamma assumed_gamma
    g=""
    [ "$2" != "-" ] && g="gamma $2"
    cat > "$tmp/s.pov" <<POV
#version 3.7;
global_settings { assumed_gamma $3 }
camera { orthographic location <1, 0.5, -1> look_at <1, 0.5, 0> right 2*x up y }
plane { z, 0 pigment { image_map { "$here/$1" $g } scale <2, 1, 1> } finish { ambient 1 diffuse 0 } }
POV
    (cd "$tmp" && povray +Is.pov +Oo.exr +FE +W2 +H1 -A -D -GA File_Gamma=1.0 >log 2>&1) || { cat "$tmp/log"; exit 1; }
    v=$(oiiotool --dumpdata "$tmp/o.exr" | awk -F: '/Pixel/ {split($2, c, " "); printf " %s", c[1]}')
    echo "$1 $2 $3$v" >> povray_values.txt
}
for f in plain.png srgb.png gama10.png gama45.png oiio.png grey.tga grey.tif grey.bmp grey.jpg grey.ppm grey.pgm grey.exr grey.hdr; do
    render "$f" - 1.0
    render "$f" - 2.2
done
for f in plain.png gama45.png grey.ppm grey.tif grey.exr grey.jpg; do
    render "$f" 1.0 1.0
    render "$f" 2.2 1.0
    render "$f" srgb 1.0
    render "$f" 1.8 2.2
done
cat povray_values.txt
