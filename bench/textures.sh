#!/bin/bash
# The texture bench of issue 12: texture-heavy scenes (marble/granite/wood/agate with
# turbulence; bumps, wrinkles, dents, a numerical-gradient normal; image maps and a bump map;
# crackle) timed against POV-Ray 3.7 at 1280x960 +A0.3 -J, all cores, runs alternated
# (bench/paired.py). The figure that counts is the CPU-time ratio povtrace / POV-Ray.
#
# usage: bench/textures.sh [povtrace binary] [runs]   (default build/povtrace, 3 runs)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-$here/../build/povtrace}
runs=${2:-3}
nice -n 10 python3 "$here/paired.py" --povtrace "$bin" --runs "$runs" --size 1280x960 --opts "+A0.3" \
  --out "$here/results/textures/paired.md" "$here"/scenes/textures/*.pov
