#!/usr/bin/env python3
"""Writes knife.png, an example user brush for the painterly look: a palette-knife
smear (a hard-edged wedge with scrape marks), 8-bit grayscale, white = opaque.
Uses only the Python standard library (zlib for the PNG stream)."""
import math
import struct
import zlib
from pathlib import Path

SIZE = 128


def alpha(x, y):
    s, t = (x + 0.5) / SIZE, (y + 0.5) / SIZE
    if not 0.08 < s < 0.94:
        return 0.0
    # A wedge: wide where the knife starts (left), narrowing to a point.
    u = (s - 0.08) / 0.86
    half = 0.2 * (1.0 - u) ** 0.8 + 0.01
    across = abs(t - 0.5 - 0.04 * math.sin(3.0 * u))
    if across > half:
        return 0.0
    # Scrape marks: thin lighter lines along the stroke, and a dense ridge at the edges.
    scrape = 0.75 + 0.25 * math.sin(t * 90.0 + 3.0 * math.sin(s * 7.0))
    ridge = 1.0 if across > 0.8 * half else scrape
    start = min(1.0, (s - 0.08) / 0.03)
    return max(0.0, min(1.0, ridge * start))


def png(path, pixels):
    rows = b"".join(b"\x00" + bytes(row) for row in pixels)
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    header = struct.pack(">IIBBBBB", SIZE, SIZE, 8, 0, 0, 0, 0)
    Path(path).write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


if __name__ == "__main__":
    image = [[round(255 * alpha(x, y)) for x in range(SIZE)] for y in range(SIZE)]
    png(Path(__file__).with_name("knife.png"), image)
