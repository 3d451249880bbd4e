#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Malformed-input checks of the doorgeom tools (docs/robustness.md), one CTest test per case.

usage: robustness.py CASE DOORGEOM DOORGEOM_SYNTH DATASET WORKDIR

Each case writes its inputs into WORKDIR/CASE (standard library only: PNG chunks, PGM, PCD and
JSON made byte by byte), runs the tool and checks that bad input gives exit status 2 with exactly
one line on stderr, that nothing is left behind (no output, no temporary file), and that good
input still works. DATASET is a small doorgeom-synth corridor_door_views dataset (a fixture).
"""
import json
import os
import shutil
import struct
import subprocess
import sys
import zlib


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def png(width, height, idat, colour_type=0, bit_depth=8):
    def chunk(kind, data):
        c = kind + data
        return struct.pack(">I", len(data)) + c + struct.pack(">I", zlib.crc32(c) & 0xFFFFFFFF)

    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", idat) +
            chunk(b"IEND", b""))


def pcd(points, data="ascii", fields="x y z", size="4 4 4", types="F F F", width=None,
        height="1", count="1 1 1", npoints=None, body=None):
    n = len(points)
    head = ("VERSION 0.7\nFIELDS %s\nSIZE %s\nTYPE %s\nCOUNT %s\nWIDTH %s\nHEIGHT %s\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %s\nDATA %s\n" %
            (fields, size, types, count, width if width is not None else n, height,
             npoints if npoints is not None else n, data))
    if body is None:
        body = "".join("%s %s %s\n" % p for p in points)
    return head.encode() + (body if isinstance(body, bytes) else body.encode())


class Case:
    def __init__(self, name, tool, synth, dataset, work):
        self.tool, self.synth, self.dataset = tool, synth, dataset
        self.dir = os.path.join(work, name)
        shutil.rmtree(self.dir, ignore_errors=True)
        os.makedirs(self.dir)

    def path(self, name):
        return os.path.join(self.dir, name)

    def write(self, name, data):
        p = self.path(name)
        with open(p, "wb") as f:
            f.write(data if isinstance(data, bytes) else data.encode())
        return p

    def run(self, args, status, stderr_has=None, stdout=None, timeout=60):
        before = set(os.listdir(self.dir))
        out = open(stdout, "wb") if stdout else subprocess.PIPE
        try:
            r = subprocess.run([self.tool] + args, stdout=out, stderr=subprocess.PIPE,
                               timeout=timeout, cwd=self.dir)
        except subprocess.TimeoutExpired:
            fail("%s: no answer within %d s" % (args, timeout))
        finally:
            if stdout:
                out.close()
        err = r.stderr.decode(errors="replace")
        if r.returncode != status:
            fail("%s: exit status %d, expected %d; stderr: %s" % (args, r.returncode, status, err))
        if status != 0:
            lines = err.rstrip("\n").split("\n")
            if not err.strip() or len(lines) != 1:
                fail("%s: expected one line on stderr, got %r" % (args, err))
            if stderr_has and stderr_has not in err:
                fail("%s: stderr %r lacks %r" % (args, err, stderr_has))
            left = set(os.listdir(self.dir)) - before
            if left:
                fail("%s: failed but left %s behind" % (args, sorted(left)))
        print("ok: %s -> %d %s" % (" ".join(args), r.returncode, err.strip()[:150]))
        return r


def gray_image(c):
    return os.path.join(c.dataset, "000000_gray.png")


def case_png_null_failure_reason(c):  # defect 1
    bad = c.write("deflate_type3.png", png(64, 48, b"\x78\x9c" + b"\xff" * 50))
    c.run(["detect", "lines", bad], 2, "cannot read image")
    c.run(["segments", bad], 2, "deflate_type3.png")


def case_png_chunk_length(c):  # found by fuzz_image_read: stb allocates a chunk's declared length
    head = png(64, 48, b"")[:33]  # signature and IHDR
    bad = head + struct.pack(">I", 0x6A000058) + b"IDAT" + b"\x78\x9c" + b"\0" * 40
    p = c.write("chunk_length.png", bad)
    c.run(["segments", p], 2, "a chunk runs past the end of the file", timeout=10)
    c.run(["segments", c.write("truncated.png", png(8, 8, zlib.compress(b"\0" * 72))[:-20])], 2)


def case_pnm_header_overflow(c):  # found by fuzz_image_read: stb's int overflows on a long number
    bad = b"P6000000000000000000000000000008000000000000000002000000000\x01\x89PN\nG"
    p = c.write("overflow.ppm", bad)
    c.run(["segments", p], 2, "a header number is too large", timeout=10)
    # Nine digits still parse (and are then refused by the size limit, not by the header scan).
    p = c.write("nine_digits.pgm", b"P5 999999999 1 255\n" + b"\0" * 16)
    c.run(["segments", p], 2, "exceeds the limits", timeout=10)


def case_pixel_limit(c):  # defect 2
    pgm = c.write("huge.pgm", b"P5\n30000 30000\n255\n" + b"\0" * 100)
    c.run(["segments", pgm], 2, "exceeds the limits", timeout=20)
    big = c.write("huge.png", png(20000, 20000, zlib.compress(b"\0" * 20001)))
    c.run(["detect", "lines", big], 2, "exceeds the limits", timeout=20)
    strip = c.write("strip.png", png(16777216, 1, zlib.compress(b"\0" * 16777217, 9)))
    c.run(["segments", strip], 2, "per side", timeout=20)
    c.run(["detect", "lines", gray_image(c), "--max-pixels", "1000"], 2, "--max-pixels")
    c.run(["detect", "lines", gray_image(c), "--max-pixels", "12x"], 2, "--max-pixels")
    c.run(["segments", gray_image(c), "--max-pixels", "100000000", "--csv", c.path("s.csv")], 0)


def case_pcd_sizes(c):  # defects 3 and 4
    p = c.write("points_1e12.pcd", pcd([(1, 2, 3)], npoints="1000000000000",
                                       width="1000000000000"))
    c.run(["detect", "leaf", p], 2, "points_1e12.pcd", timeout=20)
    hdr = pcd([], data="binary_compressed", npoints="300000000", width="300000000", body=b"")
    p = c.write("compressed.pcd", hdr + struct.pack("<II", 8, 3600000000) + b"\0" * 8)
    c.run(["detect", "leaf", p], 2, "compressed.pcd", timeout=20)
    p = c.write("wrap.pcd", pcd([(1, 2, 3)] * 4, width="4611686018427387905", height="4",
                                npoints="4"))
    c.run(["detect", "leaf", p], 2, "WIDTH * HEIGHT overflows")


def case_voxel_overflow(c):  # defect 5
    p = c.write("far.pcd", pcd([(-1e30, 0, 1), (1, 0, 1), (1, 1, 1)]))
    c.run(["detect", "leaf", p], 2, "leaf_size")
    rows = [(0.01 * (i % 20), 0.01 * (i // 20), 1.0) for i in range(400)]
    c.run(["detect", "leaf", c.write("plane.pcd", pcd(rows))], 0)


def case_json_casts(c):  # defect 8
    for name, doc, key in [("ksize.json", '{"blur.ksize": 1e300}', "blur.ksize"),
                           ("reach.json", '{"fill.vertical_reach": 1e10}', "fill.vertical_reach"),
                           ("frac.json", '{"blur.ksize": 2.5}', "blur.ksize")]:
        c.run(["detect", "lines", gray_image(c), "--params", c.write(name, doc)], 2, key)
    ds = c.path("dataset")
    os.makedirs(ds)
    shutil.copy(os.path.join(c.dataset, "000000_gray.png"), ds)
    with open(os.path.join(c.dataset, "000000_truth.json")) as f:
        truth = json.load(f)
    truth["camera"]["width"] = 1e300
    with open(os.path.join(ds, "000000_truth.json"), "w") as f:
        f.write(json.dumps(truth).replace("1e+300", "1e300"))
    with open(os.path.join(ds, "dataset.json"), "w") as f:
        json.dump({"schema": "doorgeom-synth-dataset/1", "preset": "corridor_door_views",
                   "frames": ["000000"]}, f)
    c.run(["eval", "lines", ds], 2, "camera.width")


def case_write_errors(c):  # defect 12
    img = gray_image(c)
    c.run(["detect", "lines", img, "--json", "/dev/full"], 2, "/dev/full")
    c.run(["detect", "lines", img, "--overlay", "/dev/full", "--json", c.path("d.json")], 2,
          "/dev/full")
    c.run(["detect", "lines", img], 2, "standard output", stdout="/dev/full")
    c.run(["segments", img, "--overlay", "/dev/full"], 2, "/dev/full")
    rows = [(0.01 * (i % 20), 0.01 * (i // 20), 1.0) for i in range(400)]
    p = c.write("plane.pcd", pcd(rows))
    c.run(["detect", "leaf", p, "--json", "/dev/full"], 2, "/dev/full")
    c.run(["eval", "lines", c.dataset, "--json", "/dev/full"], 2, "/dev/full", timeout=120)
    c.run(["detect", "lines", img, "--json", c.path("no_such_dir/x.json")], 2, "x.json")


def case_nothing_half_written(c):  # defect 13
    img = gray_image(c)
    for ov in ("ov.png", "ov.svg"):
        c.run(["detect", "lines", img, "--overlay", c.path(ov), "--json", "/nonexistent/x.json"],
              2, "/nonexistent/x.json")
    c.run(["segments", img, "--overlay", c.path("ov.png"), "--csv", "/nonexistent/s.csv"], 2)
    c.run(["detect", "lines", img, "--overlay", c.path("ov.png"), "--json", c.path("d.json")], 0)
    for f in ("ov.png", "d.json"):
        if not os.path.isfile(c.path(f)):
            fail("the successful run did not write " + f)
    json.load(open(c.path("d.json")))


def case_leaf_json_escaped(c):  # defect 14
    rows = [(0.01 * (i % 20), 0.01 * (i // 20), 1.0) for i in range(400)]
    p = c.write('we"ird\\name.pcd', pcd(rows))
    r = c.run(["detect", "leaf", p], 0)
    doc = json.loads(r.stdout.decode())
    if doc["file"] != p:
        fail("file %r != %r" % (doc["file"], p))
    c.run(["detect", "leaf", p, "--json", c.path("leaf.json")], 0)
    if json.load(open(c.path("leaf.json")))["file"] != p:
        fail("--json file name")


def case_exit_codes(c):  # defect 15
    c.run(["detect", "leaf", c.dir], 2, "is a directory")
    c.run(["detect", "lines", gray_image(c), "--params", c.dir], 2, "is a directory")
    c.run(["detect", "lines", c.dir], 2, "is a directory")
    p = c.write("bad_header.pcd", pcd([(1, 2, 3)], count="1 1"))
    c.run(["detect", "leaf", p], 2, "bad_header.pcd: COUNT does not match FIELDS")
    c.run(["detect", "leaf", c.path("missing.pcd")], 2, "missing.pcd")


def case_json_reader_strict(c):  # defect 16
    for name, doc in [("u.json", '{"fill_ratio_min": "\\uZZZZ"}'),
                      ("nan.json", '{"fill_ratio_min": -nan}'),
                      ("inf.json", '{"fill_ratio_min": inf}'),
                      ("hex.json", '{"fill_ratio_min": 0x1p-1}'),
                      ("trailing.json", '{"fill_ratio_min": 0.5} x')]:
        c.run(["detect", "lines", gray_image(c), "--params", c.write(name, doc)], 2,
              name + ": invalid JSON")
    c.run(["detect", "lines", gray_image(c), "--params",
           c.write("ok.json", '{"fill_ratio_min": 0.6, "blur.ksize": 5.0}')], 0)


def case_pcd_strict(c):  # defect 17
    for name, kw, msg in [("type.pcd", {"types": "X X X"}, "TYPE must be F, I or U"),
                          ("size.pcd", {"size": "2 4 4"}, "SIZE 2 is not a size of TYPE F")]:
        c.run(["detect", "leaf", c.write(name, pcd([(1, 2, 3)], **kw))], 2, msg)
    c.run(["detect", "leaf", c.write("num.pcd", pcd([("1abc", 2, 3)]))], 2, "bad ascii value")


def case_eval_leaf_index(c):  # defect 18
    rows = [(0.01 * (i % 20), 0.01 * (i // 20), 1.0) for i in range(400)]
    c.write("a.pcd", pcd(rows))
    for body, msg in [("a.pcd,1,1e300,0\n", "distance"), ("a.pcd,abc,1.0,0\n", "label"),
                      ("a.pcd,1,1.0\n", "expected 4 fields"), ("a.pcd,1,1.0,nan\n", "angle")]:
        c.write("index.csv", "file,label,distance,angle\n" + body)
        c.run(["eval", "leaf", c.dir], 2, "index.csv:2: " + msg)
    c.write("index.csv", "file,label,distance,angle\na.pcd,1,1.0,0\na.pcd,0,,\n")
    r = c.run(["eval", "leaf", c.dir], 0)
    if b"negatives: 1" not in r.stdout:
        fail("eval leaf output: %r" % r.stdout)


def case_synth_write_errors(c):  # defect 12, doorgeom-synth
    r = subprocess.run([c.synth, "--preset", "corridor_door_views", "--count", "1", "--pcd",
                        "none", "--out", "/dev/full/x"], stderr=subprocess.PIPE)
    if r.returncode != 2:
        fail("doorgeom-synth into /dev/full/x: exit %d" % r.returncode)
    print("ok: doorgeom-synth /dev/full/x -> 2")


CASES = {k[5:]: v for k, v in globals().items() if k.startswith("case_")}

if __name__ == "__main__":
    if len(sys.argv) != 6 or sys.argv[1] not in CASES:
        sys.exit("usage: robustness.py {%s} DOORGEOM DOORGEOM_SYNTH DATASET WORKDIR" %
                 "|".join(sorted(CASES)))
    name, tool, synth, dataset, work = sys.argv[1:]
    CASES[name](Case(name, tool, synth, dataset, work))
    print("PASS " + name)
