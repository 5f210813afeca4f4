#!/bin/bash
# A one-line-per-scene summary of how povtrace compares with the POV-Ray references:
# render time (povtrace vs. POV-Ray's, from reference/README.md), PSNR, fraction of
# pixels off by > 2/255, and the verdict at the standard thresholds (40 dB / 0.5%).
# The ctest image tests are the authority (with per-scene thresholds); this is for a
# quick overview while working.
#
# usage: tests/image/image_report.sh [BUILD_DIR [name ...]]
#   BUILD_DIR holds povtrace and tests/image/compare_images (default: build/ under the repository);
#   renders and failure images go to BUILD_DIR/image-report/<name>/.
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}; shift || true
povtrace=${POVTRACE:-$build/povtrace}
compare=$build/tests/image/compare_images
inc=/usr/share/povray-3.7/include
[ -x "$povtrace" ] || { echo "no povtrace at $povtrace (set POVTRACE=...)"; exit 2; }
[ -x "$compare" ] || { echo "no compare_images at $compare"; exit 2; }

declare -A vscene vaa
while read -r img scene opts; do
  case "$img" in ''|'#'*) continue ;; esac
  vscene[$img]=$scene; vaa[$img]=$opts
done < "$root/reference/variants.txt"

names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "$root"/reference/*.png; do names+=("$(basename "$f" .png)"); done
fi

printf '%-20s %8s %8s %9s %9s  %s\n' scene povtrace povray "PSNR dB" "off %" verdict
pass=0; total=0
for n in "${names[@]}"; do
  scene=${vscene[$n]:-$n}; aa=${vaa[$n]:-"+A0.3 +AM1 +R3 -J"}
  out=$build/image-report/$n; mkdir -p "$out"; rm -f "$out"/*.png
  pov_t=$(grep -F "| $n.png |" "$root/reference/README.md" | awk -F'|' '{gsub(/ /,"",$4); print $4}')
  s=$(date +%s.%N)
  (cd "$root/examples" && "$povtrace" +I"$scene.pov" +O"$out/render.png" +W320 +H240 $aa +L$inc \
     >"$out/log.txt" 2>&1)
  rc=$?
  t=$(printf %.2f "$(echo "$(date +%s.%N) - $s" | bc)")
  total=$((total + 1))
  if [ $rc -ne 0 ] || [ ! -f "$out/render.png" ]; then
    msg=$(grep -m1 -v '^\s*$' "$out/log.txt" | cut -c1-70)
    printf '%-20s %8s %8s %9s %9s  %s\n' "$n" "$t" "$pov_t" - - "RENDER FAILED: $msg"
    continue
  fi
  line=$("$compare" "$out/render.png" "$root/reference/$n.png" --out-dir "$out" | head -1)
  psnr=$(sed -n 's/^PSNR \([^ ]*\) dB.*/\1/p' <<< "$line")
  frac=$(sed -n 's/.* = \([0-9.]*\)% (max.*/\1/p' <<< "$line")
  verdict=FAIL
  if "$compare" "$out/render.png" "$root/reference/$n.png" >/dev/null; then verdict=pass; pass=$((pass + 1)); fi
  printf '%-20s %8s %8s %9s %9s  %s\n' "$n" "$t" "$pov_t" "$psnr" "$frac" "$verdict"
done
echo "$pass of $total pass at 40 dB / 0.5%"
