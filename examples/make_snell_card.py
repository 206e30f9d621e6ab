#!/usr/bin/env python3
"""Writes snell_card.png, the image-map texture of magnifier.pov: a 128x128 test card.

Four tinted quadrants, a fine one-pixel grid every 8 pixels (which aliases when minified and
shows off texture filtering), concentric rings in the upper half and the word SNELL below them in a 5x7 pixel
font. Plain Python (zlib for the PNG stream), so the texture is reproducible from this file:

    python3 examples/make_snell_card.py examples/snell_card.png
"""
import struct
import sys
import zlib

SIZE = 128

# 5x7 glyphs, one string per row, '#' = ink.
GLYPHS = {
    "S": [" ####", "#    ", "#    ", " ### ", "    #", "    #", "#### "],
    "N": ["#   #", "##  #", "# # #", "#  ##", "#   #", "#   #", "#   #"],
    "E": ["#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#####"],
    "L": ["#    ", "#    ", "#    ", "#    ", "#    ", "#    ", "#####"],
}


def card():
    quadrant = [[(235, 120, 90), (90, 170, 235)], [(120, 215, 110), (240, 205, 80)]]
    px = [[quadrant[y * 2 // SIZE][x * 2 // SIZE] for x in range(SIZE)] for y in range(SIZE)]
    for y in range(SIZE):
        for x in range(SIZE):
            if x % 8 == 0 or y % 8 == 0:
                px[y][x] = (30, 30, 40)
            d2 = (x - 63.5) ** 2 + (y - 39.5) ** 2
            for r in (8, 15, 22):
                if (r - 1.2) ** 2 <= d2 <= (r + 1.2) ** 2:
                    px[y][x] = (255, 255, 255)
    # The word, three pixels per font pixel, white with a dark outline, in the lower half.
    scale, word = 3, "SNELL"
    width = (len(word) * 6 - 1) * scale
    x0, y0 = (SIZE - width) // 2, 80
    ink = set()
    for i, ch in enumerate(word):
        for gy, row in enumerate(GLYPHS[ch]):
            for gx, c in enumerate(row):
                if c == "#":
                    for sy in range(scale):
                        for sx in range(scale):
                            ink.add((x0 + (i * 6 + gx) * scale + sx, y0 + gy * scale + sy))
    for (x, y) in ink:
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                if (x + dx, y + dy) not in ink:
                    px[y + dy][x + dx] = (20, 20, 30)
    for (x, y) in ink:
        px[y][x] = (255, 255, 255)
    return px


def write_png(path, px):
    h, w = len(px), len(px[0])
    raw = b"".join(b"\0" + bytes(c for p in row for c in p) for row in px)

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


if __name__ == "__main__":
    write_png(sys.argv[1] if len(sys.argv) > 1 else "snell_card.png", card())
