#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Seed corpora of doorgeom's fuzz targets (fuzz/*.cpp), written with the standard library only.

usage: make_seeds.py OUT_DIR        (writes OUT_DIR/<target>/seed_*)

Each seed is a small valid (or almost valid) input of its target's format, so that the fuzzer
starts from the parsers' deep paths: PCD in all three DATA layouts, PNG / PGM / PFM images, a
parameter file with every kind of value, a grey image with a door-like rectangle, a cloud with a
wall and a door leaf, and segments of a door frame.
"""
import json
import math
import os
import struct
import sys
import zlib


def write(d, name, data):
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def lzf_literals(b):
    out = bytearray()
    for i in range(0, len(b), 32):
        chunk = b[i:i + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


def pcd_seeds(d):
    pts = [(0.1 * (i % 5), 0.1 * (i // 5), 1.0 + 0.01 * i) for i in range(20)]
    head = ("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 5\nHEIGHT 4\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 20\nDATA %s\n")
    write(d, "seed_ascii.pcd", head % "ascii" + "".join("%g %g %g\n" % p for p in pts))
    rec = b"".join(struct.pack("<fff", *p) for p in pts)
    write(d, "seed_binary.pcd", (head % "binary").encode() + rec)
    fm = b"".join(struct.pack("<f", p[k]) for k in range(3) for p in pts)
    comp = lzf_literals(fm)
    write(d, "seed_compressed.pcd", (head % "binary_compressed").encode() +
          struct.pack("<II", len(comp), len(fm)) + comp)
    write(d, "seed_types.pcd", "VERSION .6\nFIELDS x y z i\nSIZE 8 2 1 4\nTYPE F I U F\n"
          "WIDTH 2\nPOINTS 2\nDATA binary\n".encode() + struct.pack("<dhBf", 1.5, -2, 3, 0.5) * 2)


def png(w, h, raw, colour=0, depth=8):
    def chunk(kind, data):
        c = kind + data
        return struct.pack(">I", len(data)) + c + struct.pack(">I", zlib.crc32(c) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, colour,
                                                             0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def image_seeds(d):
    w, h = 8, 6
    gray = b"".join(b"\0" + bytes((x * 30 + y * 10) & 255 for x in range(w)) for y in range(h))
    # first byte: reader selector (0 image, 1 depth png, 3 depth pfm)
    write(d, "seed_gray.png", b"\0" + png(w, h, gray))
    rgb = b"".join(b"\0" + bytes(((x * 40) & 255, y * 40, 128) * 1)[:3] * 1 for y in range(h)
                   for x in range(1))
    rgb = b"".join(b"\0" + b"".join(bytes(((x * 40) & 255, (y * 40) & 255, 128)) for x in range(w))
                   for y in range(h))
    write(d, "seed_rgb.png", b"\0" + png(w, h, rgb, colour=2))
    g16 = b"".join(b"\0" + b"".join(struct.pack(">H", 1000 + 100 * x) for x in range(w))
                   for y in range(h))
    write(d, "seed_depth16.png", b"\1" + png(w, h, g16, depth=16))
    write(d, "seed_gray.pgm", b"\0" + b"P5\n8 6\n255\n" + bytes(range(48)))
    write(d, "seed_depth.pfm", b"\3" + b"Pf\n8 6\n-1.0\n" +
          b"".join(struct.pack("<f", 1.0 + 0.1 * i) for i in range(48)))


def params_seeds(d):
    write(d, "seed_full.json", json.dumps({
        "preset": "paper", "fill_ratio_min": 0.55, "lsd.quant": 2.0, "canny.low_threshold": 40,
        "blur.ksize": 5, "fill.vertical_reach": 2, "merge_verticals": True, "min_delta": 0.1}))
    write(d, "seed_doorgeom.json", '{"preset": "doorgeom", "chain_verticals": false}')
    write(d, "seed_escape.json", '{"preset": "p\\u0061per", "blur.sigma": 1e0}')


def line_door_seeds(d):
    w, h = 48, 40
    img = bytearray([200] * (w * h))
    for y in range(6, h):
        for x in range(14, 34):
            if x in (14, 15, 32, 33) or y in (6, 7):
                img[y * w + x] = 40
    write(d, "seed_door", bytes([w - 1, h - 1, 0]) + bytes(img))
    write(d, "seed_door_paper", bytes([w - 1, h - 1, 1]) + bytes(img))
    write(d, "seed_noise", bytes([15, 15, 0]) + bytes((i * 37) & 255 for i in range(256)))


def leaf_seeds(d):
    pts = []
    for iy in range(20):
        for ix in range(20):
            x, y = -0.5 + 0.05 * ix, -1.0 + 0.1 * iy
            z = 1.5 if -0.2 < x < 0.2 else 1.54  # a leaf 4 cm in front of the wall
            pts.append((x, y, z))
    def enc(p):
        return struct.pack("<hhh", *(int(round(v * 1000)) for v in p))
    body = b"".join(enc(p) for p in pts)
    write(d, "seed_wall_leaf", b"\0" + body)
    write(d, "seed_wall_leaf_organized", b"\2" + body)
    write(d, "seed_paper", b"\1" + body)


def segment_seeds(d):
    segs = [(10, 10, 10, 90), (11, 12, 11, 88), (40, 10, 40, 90), (41, 11, 41, 89),
            (10, 10, 40, 10), (12, 11, 39, 11), (0, 95, 60, 96)]
    body = b"".join(struct.pack("<hhhh", *(4 * v for v in s)) for s in segs)
    write(d, "seed_frame", bytes([5, 1]) + body)
    write(d, "seed_nan", bytes([3, 0]) + body + struct.pack("<hhhh", -32768, 0, 4, 4))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    pcd_seeds(os.path.join(out, "fuzz_pcd_read"))
    image_seeds(os.path.join(out, "fuzz_image_read"))
    params_seeds(os.path.join(out, "fuzz_params_file"))
    line_door_seeds(os.path.join(out, "fuzz_line_doors"))
    leaf_seeds(os.path.join(out, "fuzz_door_leaf"))
    segment_seeds(os.path.join(out, "fuzz_segment_clusters"))
