#!/usr/bin/env bash
# Seeds for povtrace_file_fuzz (file_fuzz.cpp) in folder $1: each seed is one selector byte
# (0 df3, 1 TrueType, 2 PNG, 3 GIF) and a real file: the test fixtures' PNG and GIF files,
# the fonts of Debian's povray-includes, and small df3 files written here.
set -euo pipefail
out=${1:?usage: make_file_seeds.sh OUTDIR}
here=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
seed() {  # selector file name
  { printf "\\x$(printf %02x "$1")"; cat "$2"; } > "$out/$3"
}
python3 - "$out" <<'PY'
import struct, sys
out = sys.argv[1]
for w, (nx, ny, nz) in ((1, (2, 3, 4)), (2, (3, 2, 2)), (4, (1, 1, 5))):
    vals = [(i * 37) % (1 << (8 * w)) for i in range(nx * ny * nz)]
    body = b"".join(v.to_bytes(w, "big") for v in vals)
    with open(f"{out}/df3_{w}", "wb") as f:
        f.write(b"\x00" + struct.pack(">HHH", nx, ny, nz) + body)
PY
for f in "$here"/tests/unit/texture/*/*.png "$here"/tests/errors/cases/*.png; do seed 2 "$f" "png_$(basename "$f")"; done
for f in "$here"/tests/unit/texture/*/*.gif; do seed 3 "$f" "gif_$(basename "$f")"; done
for f in /usr/share/povray-3.7/include/*.ttf; do [ -e "$f" ] && seed 1 "$f" "ttf_$(basename "$f")"; done
ls "$out" | wc -l
