#!/bin/bash
# The benchmark of issue 4: povtrace vs POV-Ray 3.7, run time against error.
#
#   bash bench/run.sh [--quick] [--runs N] [--size WxH] [--only REGEX] [--skip-growth]
#
# Installs what it needs from Debian when missing (as root: povray, povray-includes,
# povray-examples, gnuplot-nox, build tools and povtrace's libraries), builds povtrace and
# bench/image_error in Release into $BUILD (default: <repo>/build-bench), generates the big
# scenes (bench/gen_scenes.py), then runs bench/bench.py, which writes
# bench/results/{results.csv,results.md,error_vs_time.png,growth.png}.
# --quick: 2 runs per point, 3 quality settings, a few scenes (for development).
# Renders and references are kept in bench/renders/ (delete it to re-render references).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
build=${BUILD:-$root/build-bench}

need=()
command -v povray >/dev/null || need+=(povray)
[ -d /usr/share/povray-3.7/include ] || need+=(povray-includes)
[ -d /usr/share/povray-3.7/scenes ] || need+=(povray-examples)
command -v gnuplot >/dev/null || need+=(gnuplot-nox)
command -v cmake >/dev/null || need+=(cmake build-essential pkg-config)
command -v python3 >/dev/null || need+=(python3)
for p in tao-pegtl-dev libglm-dev libopenimageio-dev libtbb-dev zlib1g-dev; do
  dpkg -s "$p" >/dev/null 2>&1 || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  echo "installing: ${need[*]}"
  if [ "$(id -u)" -ne 0 ]; then echo "run as root, or install them: apt-get install ${need[*]}"; exit 1; fi
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}"
fi

if [ ! -x "$build/povtrace" ] || [ ! -x "$build/image_error" ] || [ -n "${REBUILD:-}" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPOVTRACE_TESTS=OFF >/dev/null
  cmake --build "$build" -j"$(nproc)" --target povtrace image_error
fi

python3 "$here/gen_scenes.py"
exec python3 "$here/bench.py" --povtrace "$build/povtrace" --image-error "$build/image_error" "$@"
