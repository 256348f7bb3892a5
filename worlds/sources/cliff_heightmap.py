#!/usr/bin/env python3
"""Writes worlds/bench/maps/cliff_edge.png, the height image of worlds/bench/cliff_edge.yaml:
121 x 121 pixels over 60 x 60 m (0.5 m apart), 16-bit grey, heights 0-3 m (black to white).
An upper terrace (x < 0) 2.5 m above a lower one, a cliff between them one pixel wide, a 17
degree ramp down at y = 13..18 m, gentle swells of 0.15 m on both. Standard library only:
  python3 worlds/sources/cliff_heightmap.py worlds/bench/maps/cliff_edge.png
"""
import math
import struct
import sys
import zlib

SIZE, PIXELS, TOP, RANGE = 60.0, 121, 2.5, 3.0


def height(x, y):
    swell = 0.15 * math.sin(0.31 * x + 0.7) * math.cos(0.23 * y)
    if x < 0.0:
        return TOP + swell
    if 13.0 <= y <= 18.0 and x < 8.0:  # the ramp: 2.5 m over 8 m
        return TOP * (1.0 - x / 8.0) + swell * (x / 8.0)
    return 0.5 * swell + 0.08


def main(path):
    rows = []
    for r in range(PIXELS):
        y = SIZE / 2 - r * SIZE / (PIXELS - 1)  # the top row is +y
        row = bytearray([0])  # filter: none
        for c in range(PIXELS):
            x = -SIZE / 2 + c * SIZE / (PIXELS - 1)
            v = round(max(0.0, min(1.0, height(x, y) / RANGE)) * 65535)
            row += struct.pack(">H", v)
        rows.append(bytes(row))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", PIXELS, PIXELS, 16, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(b"".join(rows), 9))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


if __name__ == "__main__":
    main(sys.argv[1])
