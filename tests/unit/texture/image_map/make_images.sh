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
# indexed.gif: 3x4, global 4-colour table, index 2 transparent; 3-bit LZW codes (a clear code
# before every two literals keeps the code width).
w, h = 3, 4
gi = [(i * 7 + i // 3) % 4 for i in range(w * h)]
g = b'GIF89a' + struct.pack('<HH', w, h) + bytes([0x81, 0, 0]) + bytes([255,0,0, 0,255,0, 0,0,255, 10,20,30])
g += bytes([0x21, 0xF9, 4, 1, 0, 0, 2, 0]) + b',' + struct.pack('<HHHH', 0, 0, w, h) + bytes([0, 2])
codes = []
for n, k in enumerate(gi):
    if n % 2 == 0: codes.append(4)
    codes.append(k)
codes.append(5)
bits = ''.join(format(c, '03b')[::-1] for c in codes)
bits += '0' * (-len(bits) % 8)
data = bytes(int(bits[i:i+8][::-1], 2) for i in range(0, len(bits), 8))
g += bytes([len(data)]) + data + bytes([0, 0x3B])
open('indexed.gif','wb').write(g)
PY
oiiotool rgb.ppm alpha.pgm --chappend --chnames R,G,B,A --attrib oiio:UnassociatedAlpha 1 -o rgba.png
oiiotool rgb.ppm alpha.pgm --chappend --chnames R,G,B,A -o rgba.exr
oiiotool rgb.ppm -o rgb.png
rm rgb.ppm alpha.pgm
