#!/bin/sh
# Regenerates internal_functions_povray.txt: POV-Ray 3.7's values of its internal functions.
cd "$(dirname "$0")" || exit 1
povray +Iinternal_functions.pov -D -F +W8 +H8 +O/dev/null 2>&1 | grep -E '^[0-9]+ ' > internal_functions_povray.txt
wc -l internal_functions_povray.txt
