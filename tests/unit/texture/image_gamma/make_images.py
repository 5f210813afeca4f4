#!/usr/bin/env python3
# Writes the 2x1 test images of image_gamma_test (grey codes 128 and 8): PNGs byte by byte
# (without chunks, with sRGB, with gAMA 1.0 and 0.45455), a PPM and a PGM; the other formats
# are made from the PPM by oiiotool (make_povray_values.sh).
import struct, zlib

def chunk(t, d):
    return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))

def png(extra):
    ihdr = struct.pack('>IIBBBBB', 2, 1, 8, 2, 0, 0, 0)
    raw = b'\x00' + bytes([128, 128, 128, 8, 8, 8])
    body = b''.join(chunk(t, d) for t, d in extra)
    return b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) + body + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b'')

open('plain.png', 'wb').write(png([]))
open('srgb.png', 'wb').write(png([(b'sRGB', b'\x00')]))
open('gama10.png', 'wb').write(png([(b'gAMA', struct.pack('>I', 100000))]))
open('gama45.png', 'wb').write(png([(b'gAMA', struct.pack('>I', 45455))]))
open('grey.ppm', 'wb').write(b'P6\n2 1\n255\n' + bytes([128, 128, 128, 8, 8, 8]))
open('grey.pgm', 'wb').write(b'P5\n2 1\n255\n' + bytes([128, 8]))
