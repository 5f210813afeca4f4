#!/bin/sh
# Writes the test images of image_map_test: rgba.png / rgba.exr / rgb.png (4x3, known bytes,
# through oiiotool) and indexed.png (5x2, 2-bit palette with tRNS, byte by byte).
set -e
cd "$(dirname "$0")"
python3 - <<'PY'
import struct, zlib
rgb = [(255,0,0),(0,255,0),(0,0,255),(128,64,32),(10,20,30),(200,100,50),(1,2,3),(250,251,252),(0,0,0),(255,255,255),(128,128,128),(77,88,99)]
alpha = [255,0,128,64,255,255,10,200,0,1,254,100]
open('rgb.ppm','wb').write(b'P6\n4 3\n255\n' + bytes(c for p in rgb for c in p))
open('alpha.pgm','wb').write(b'P5\n4 3\n255\n' + bytes(alpha))
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
idx = [[0,1,2,3,1],[3,3,2,0,2]]
raw = b''
for r in idx:
    b = [0, 0]
    for x, k in enumerate(r): b[x // 4] |= k << (6 - 2 * (x % 4))
    raw += b'\x00' + bytes(b)
png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 5, 2, 2, 3, 0, 0, 0))
png += chunk(b'PLTE', bytes([255,0,0, 0,255,0, 0,0,255, 10,20,30])) + chunk(b'tRNS', bytes([0, 128]))
png += chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b'')
open('indexed.png','wb').write(png)
PY
oiiotool rgb.ppm alpha.pgm --chappend --chnames R,G,B,A --attrib oiio:UnassociatedAlpha 1 -o rgba.png
oiiotool rgb.ppm alpha.pgm --chappend --chnames R,G,B,A -o rgba.exr
oiiotool rgb.ppm -o rgb.png
rm rgb.ppm alpha.pgm
