#!/usr/bin/env bash
# The function evaluator's speed against POV-Ray 3.7's VM on the same functions (issue 13):
# each scene calls F 20000 times at parse time, and each call evaluates a sum() of 1000 bodies,
# so a run evaluates 2e7 bodies; a run calling the trivial F = x gives the loop's own cost,
# which is subtracted. Prints ns per body and bodies per second per core, median of RUNS runs.
#   bash bench/function_speed.sh [POVTRACE] [RUNS]      (default build/povtrace, 3)
set -euo pipefail
POVTRACE=$(realpath "${1:-build/povtrace}")
RUNS=${2:-3}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
CALLS=20000
BODIES=1000
declare -A BODY=(
  [trivial]="x"
  [arith]="sum(i, 1, $BODIES, x*i - y/(i + 1) + z*z*i - (x - z)*0.5)"
  [libm]="sum(i, 1, $BODIES, sin(x*i) + sqrt(i*z*z + 1))"
  [internal]="sum(i, 1, $BODIES, f_rounded_box(x + i*0.001, y, z, 0.1, 0.5, 0.5, 0.5) + f_noise3d(x*i, y, z))"
)
for k in "${!BODY[@]}"; do
  cat > "$WORK/$k.pov" <<EOF
#version 3.7;
global_settings { assumed_gamma 1 }
#include "functions.inc"
#declare F = function { ${BODY[$k]} }
#declare S = 0;
#declare I = 0;
#while (I < $CALLS)
  #declare S = S + F(I*0.00037, 0.3, 0.7);
  #declare I = I + 1;
#end
#debug concat("S=", str(S, 0, 6), "\n")
EOF
done
# median user+system CPU seconds of RUNS runs
cpu() {
  local r=$1 scene=$2 times=()
  for _ in $(seq "$RUNS"); do
    /usr/bin/time -o "$WORK/t" -f "%U %S" "$r" "+I$scene" -D +W8 +H8 -F > /dev/null 2>&1
    times+=("$(awk '{print $1 + $2}' "$WORK/t")")
  done
  printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'
}
echo "| function body | POV-Ray ns/body | povtrace ns/body | POV-Ray M bodies/s | povtrace M bodies/s | speed-up |"
echo "|---|---|---|---|---|---|"
p0=$(cpu povray "$WORK/trivial.pov")
q0=$(cpu "$POVTRACE" "$WORK/trivial.pov")
for k in arith libm internal; do
  p=$(cpu povray "$WORK/$k.pov")
  q=$(cpu "$POVTRACE" "$WORK/$k.pov")
  awk -v k="$k" -v b="${BODY[$k]}" -v p="$p" -v q="$q" -v p0="$p0" -v q0="$q0" -v n=$((CALLS * BODIES)) 'BEGIN {
    pn = (p - p0) / n * 1e9; qn = (q - q0) / n * 1e9;
    printf "| %s: `%s` | %.1f | %.1f | %.1f | %.1f | %.2f |\n", k, b, pn, qn, 1e3 / pn, 1e3 / qn, pn / qn }'
done
