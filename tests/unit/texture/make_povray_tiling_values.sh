#!/bin/sh
# Regenerates povray_tiling_values.txt (read by tiling_test.cpp) with POV-Ray 3.7 itself:
#   tests/unit/texture/make_povray_tiling_values.sh
# Needs `povray` (3.7). POV-Ray writes the file into its
# working directory, a temporary one here, from which it is moved next to this script.
set -e
here=$(cd "$(dirname "$0")" && pwd)
INC=${POVRAY_INCLUDE:-/usr/share/povray-3.7/include}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$here/povray_tiling_values.pov" "$tmp/"
(cd "$tmp" && povray +Ipovray_tiling_values.pov +Oout.png +W8 +H8 -D -GA +L"$INC" >log 2>&1) \
    || { cat "$tmp/log"; exit 1; }
mv "$tmp/povray_tiling_values.txt" "$here/povray_tiling_values.txt"
wc -l "$here/povray_tiling_values.txt"
