#!/usr/bin/env bash
# MPI tests (docs/mpi.md): run by ctest when povtrace is built with -DPOVTRACE_MPI=ON.
#   run_mpi_test.sh identical <povtrace> <scene> <dir>   2 ranks x 1 thread == 1 process, byte for byte
#   run_mpi_test.sh rank_dies <povtrace> <scene> <dir>   a rank that exits fails the run, no image
set -uo pipefail
mode=$1 povtrace=$2 scene=$3 dir=$4
mkdir -p "$dir"
# loopback only; root needs --allow-run-as-root; 2 ranks on 2 cores may oversubscribe
MPIRUN=(mpirun -np 2 --allow-run-as-root --oversubscribe --mca btl self,vader)
fail() { echo "FAIL: $*"; exit 1; }

case $mode in
identical)
  for aa in "-A" "+A0.1 +AM1 +R2" "+A0.1 +AM2 +R2" "+A0.1 +AM3 +R2"; do
    for extra in "" "+UA +SR0.2 +ER90 +SC13 +EC0.9"; do
      rm -f "$dir"/one.png "$dir"/two.png
      "$povtrace" +I"$scene" +O"$dir/one.png" +W150 +H100 -D $aa $extra +WT2 2>"$dir/one.log" || fail "one process: $(cat "$dir/one.log")"
      "${MPIRUN[@]}" "$povtrace" +I"$scene" +O"$dir/two.png" +W150 +H100 -D $aa $extra +WT1 >"$dir/two.log" 2>&1 \
        || fail "mpirun: $(cat "$dir/two.log")"
      grep -q "on 2 ranks" "$dir/two.log" || fail "not rendered by 2 ranks: $(cat "$dir/two.log")"
      cmp "$dir/one.png" "$dir/two.png" || fail "images differ for '$aa $extra'"
      echo "ok: $aa $extra"
    done
  done
  # an animation: frames on 2 ranks, each frame's tiles shared
  rm -f "$dir"/one*.png "$dir"/two*.png
  "$povtrace" +I"$scene" +O"$dir/one.png" +W150 +H100 -D +KFF3 +KF0.5 2>"$dir/one.log" || fail "one process animation"
  "${MPIRUN[@]}" "$povtrace" +I"$scene" +O"$dir/two.png" +W150 +H100 -D +KFF3 +KF0.5 +WT1 >"$dir/two.log" 2>&1 \
    || fail "mpirun animation: $(cat "$dir/two.log")"
  for f in 1 2 3; do cmp "$dir/one$f.png" "$dir/two$f.png" || fail "frame $f differs"; done
  cmp -s "$dir/one1.png" "$dir/one2.png" && fail "frames 1 and 2 are the same image"
  echo "ok: animation"
  ;;
rank_dies)
  rm -f "$dir/dead.png"
  "${MPIRUN[@]}" -x POVTRACE_MPI_TEST_EXIT_RANK=1 "$povtrace" +I"$scene" +O"$dir/dead.png" +W300 +H200 -D +A0.1 +WT1 \
    >"$dir/dead.log" 2>&1
  rc=$?
  cat "$dir/dead.log"
  [ "$rc" -ne 0 ] || fail "mpirun returned 0 although rank 1 died"
  [ ! -e "$dir/dead.png" ] || fail "an image was written although rank 1 died"
  ls "$dir"/.dead.png.* 2>/dev/null && fail "a temporary image was left behind"
  echo "ok: rank 1 died, mpirun returned $rc, no image"
  ;;
*) fail "unknown mode $mode" ;;
esac
