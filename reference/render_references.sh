#!/bin/bash
# Renders every examples/*.pov with POV-Ray 3.7 into reference/<name>.png at the
# settings the image tests (tests/image) use, plus the variants listed in
# reference/variants.txt, and writes reference/README.md with the exact commands.
#
# usage: reference/render_references.sh [name ...]   (default: all examples)
#
# Settings: +W320 +H240 +A0.3 +AM1 +R3 -J (anti-aliasing method 1, threshold 0.3,
# depth 3, no jitter: deterministic), -D -V -GA (no display, quiet), +FN8 (8-bit
# PNG), +L<POV-Ray include dir>, POV-Ray's default render block size.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
inc=/usr/share/povray-3.7/include
size="+W320 +H240"
aa_std="+A0.3 +AM1 +R3 -J"
common="-D -V -GA +FN8 +L$inc"
povray=${POVRAY:-povray}
version=$($povray --version 2>&1 | grep -m1 -o 'POV-Ray [0-9][0-9.a-z]*')

want=("$@")
selected() {  # is image $1 (scene $2) selected on the command line?
  [ ${#want[@]} -eq 0 ] && return 0
  local w; for w in "${want[@]}"; do [ "$w" = "$1" ] || [ "$w" = "$2" ] && return 0; done
  return 1
}

# list of "image scene aa-options" jobs
jobs=()
for f in "$root"/examples/*.pov; do
  n=$(basename "$f" .pov)
  jobs+=("$n|$n|$aa_std")
done
while read -r img scene opts; do
  case "$img" in ''|'#'*) continue ;; esac
  jobs+=("$img|$scene|$opts")
done < "$here/variants.txt"

fail=0
for j in "${jobs[@]}"; do
  IFS='|' read -r img scene opts <<< "$j"
  selected "$img" "$scene" || continue
  # run from examples/ so scenes may #include files next to them
  cmd="povray +I$scene.pov +O../reference/$img.png $size $opts $common"
  start=$(date +%s.%N)
  if (cd "$root/examples" && $povray +I"$scene.pov" +O"$here/$img.png" $size $opts $common \
        >/dev/null 2>"$here/.$img.log"); then
    t=$(printf %.2f "$(echo "$(date +%s.%N) - $start" | bc)")
    printf "%-22s %5s s\n" "$img" "$t"
    rm -f "$here/.$img.log"
  else
    echo "$img: POV-Ray FAILED (log: reference/.$img.log)"; fail=1; t=fail
  fi
  echo "$img|$cmd|$t" >> "$here/.commands.new"
done

# README: merge the commands of this run with the ones already recorded
touch "$here/.commands"
if [ -f "$here/.commands.new" ]; then
  # keep the recorded rows whose image name (first field, exact) was not re-rendered
  awk -F'|' 'NR == FNR { redone[$1] = 1; next } !($1 in redone)' \
    "$here/.commands.new" "$here/.commands" > "$here/.commands.keep"
  sort "$here/.commands.keep" "$here/.commands.new" > "$here/.commands"
  rm -f "$here/.commands.new" "$here/.commands.keep"
fi
{
  echo "# POV-Ray reference images"
  echo
  echo "Rendered by \`reference/render_references.sh\` with **$version** (\`povray --version\`),"
  echo "from \`examples/\` as working directory. Standard settings for every example:"
  echo
  echo "    $size $aa_std $common"
  echo
  echo "(anti-aliasing method 1, threshold 0.3, depth 3, jitter off: deterministic; POV-Ray's"
  echo "default render block size and thread count, which do not change the result with -J)."
  echo "Extra variants with other anti-aliasing settings come from \`reference/variants.txt\`."
  echo "The image tests in \`tests/image\` render the same scenes with povtrace at the same"
  echo "settings and compare (see tests/image/CMakeLists.txt for the thresholds)."
  echo
  echo "Render time is wall-clock on the machine that made the references (2 cores)."
  echo
  echo "| image | command | time (s) |"
  echo "|---|---|---|"
  while IFS='|' read -r img cmd t; do
    echo "| $img.png | \`$cmd\` | $t |"
  done < "$here/.commands"
} > "$here/README.md"
exit $fail
