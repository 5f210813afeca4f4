#!/bin/bash
# Makes the images the image_map / bump_map / image_pattern examples read (all drawn here with
# OpenImageIO's oiiotool; no outside images). The files are committed; run again only to change them.
set -eu
cd "$(dirname "$0")"
# a colour gradient times a checker: 64x64, 16-pixel squares
oiiotool --pattern fill:topleft=1,0.1,0.1:topright=0.1,0.9,0.2:bottomleft=0.1,0.2,1:bottomright=1,0.9,0.1 64x64 3 \
         --pattern checker:width=16:height=16:color1=1,1,1:color2=0.35,0.35,0.35 64x64 3 --mul \
         -d uint8 -o tiles.png
oiiotool tiles.png -d uint8 -o tiles.tga
oiiotool tiles.png -d uint8 -o tiles.ppm
oiiotool tiles.png --quality 95 -d uint8 -o tiles.jpg
# stripes for the sphere and the cylinder: 128x64
oiiotool --pattern fill:left=0.9,0.2,0.1:right=0.1,0.3,0.9 128x64 3 \
         --pattern checker:width=8:height=64:color1=1,1,1:color2=0.2,0.2,0.2 128x64 3 --mul \
         -d uint8 -o stripes.png
oiiotool stripes.png --quality 95 -d uint8 -o stripes.jpg
oiiotool stripes.png -d uint8 -o stripes.tga
# a height field for bump_map: grey rings (PGM)
oiiotool --pattern checker:width=8:height=8:color1=1:color2=0 64x64 1 --blur 5x5 -d uint8 -o bumps.pgm
# a mask with alpha for image_pattern and transmit: 32x32 RGBA
oiiotool --pattern fill:top=1,1,1,1:bottom=1,1,1,0 32x32 4 -d uint8 -o mask.png
# a palette image (PNG, colour type 3): a red/blue checker, 32x32, for per-index filter/transmit
# (written by hand: oiiotool writes no palette PNGs, and POV-Ray 3.7 does not read its GIFs)
python3 - <<'PY'
import struct, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
rows = b''.join(b'\0' + bytes(((x // 8) + (y // 8)) & 1 for x in range(32)) for y in range(32))
png = (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 32, 32, 8, 3, 0, 0, 0)) +
       chunk(b'PLTE', bytes([230, 26, 26, 26, 26, 230])) + chunk(b'IDAT', zlib.compress(rows, 9)) + chunk(b'IEND', b''))
open('palette.png', 'wb').write(png)
PY
# a palette image with four indices for material_map: 16x16, index (x // 4 + y // 4) % 4
python3 - <<'PY'
import struct, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
rows = b''.join(b'\0' + bytes(((x // 4) + (y // 4)) % 4 for x in range(16)) for y in range(16))
png = (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 16, 16, 8, 3, 0, 0, 0)) +
       chunk(b'PLTE', bytes([0, 0, 0, 80, 80, 80, 160, 160, 160, 240, 240, 240])) +
       chunk(b'IDAT', zlib.compress(rows, 9)) + chunk(b'IEND', b''))
open('materials.png', 'wb').write(png)
PY
