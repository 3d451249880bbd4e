#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""`doorgeom detect leaf --up`: a cloud in the camera's optical frame (x right, y down, z forward)
and the same cloud turned into a z-up body frame (ROS REP 103: x forward, y left, z up) give the
same door when the second is told `--up 0,0,1`; without it the z-up cloud gives none.

usage: leaf_up.py DOORGEOM CLOUD.pcd (ASCII, fields x y z [rgb]) WORKDIR
"""
import json
import os
import subprocess
import sys


def fail(msg):
    print("FAIL leaf_up: " + msg)
    sys.exit(1)


def to_body_frame(src, dst):
    """Writes `src` with every point (x, y, z) as (z, -x, -y): the body frame of REP 103."""
    with open(src) as f:
        lines = f.read().split("\n")
    out, data = [], False
    for line in lines:
        if data and line.strip():
            v = line.split()
            x, y, z = v[0], v[1], v[2]
            if "nan" in (x.lower(), y.lower(), z.lower()):
                out.append(line)
                continue
            neg = lambda s: s[1:] if s.startswith("-") else "-" + s
            out.append(" ".join([z, neg(x), neg(y)] + v[3:]))
        else:
            out.append(line)
            if line.startswith("DATA"):
                if line.split()[1] != "ascii":
                    fail(src + " is not an ASCII PCD")
                data = True
    with open(dst, "w") as f:
        f.write("\n".join(out))


def doors(tool, cloud, *extra):
    r = subprocess.run([tool, "detect", "leaf", cloud] + list(extra), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, timeout=300)
    if r.returncode != 0:
        fail("detect leaf %s: exit %d: %s" % (cloud, r.returncode, r.stderr.decode()))
    return json.loads(r.stdout.decode())["doors"]


def main():
    tool, cloud, work = sys.argv[1:]
    os.makedirs(work, exist_ok=True)
    body = os.path.join(work, "cloud_z_up.pcd")
    to_body_frame(cloud, body)
    camera = doors(tool, cloud)
    if len(camera) != 1:
        fail("%d doors in the camera-frame cloud, expected 1" % len(camera))
    z_up = doors(tool, body, "--up", "0,0,1")
    if len(z_up) != 1:
        fail("%d doors in the z-up cloud with --up 0,0,1, expected 1" % len(z_up))
    a, b = camera[0], z_up[0]
    for key in ("width", "height"):
        if abs(a[key] - b[key]) > 0.02:
            fail("%s %.3f in the camera frame, %.3f in the z-up frame" % (key, a[key], b[key]))
    # the same corners, turned: (x, y, z) -> (z, -x, -y)
    for p, q in zip(a["corners"], b["corners"]):
        turned = (p[2], -p[0], -p[1])
        if max(abs(u - v) for u, v in zip(turned, q)) > 0.03:
            fail("corner %s (turned %s) vs %s" % (p, turned, q))
    if doors(tool, body):
        fail("the z-up cloud gives a door without --up")
    print("PASS leaf_up: width %.3f / %.3f m, height %.3f / %.3f m" %
          (a["width"], b["width"], a["height"], b["height"]))


if __name__ == "__main__":
    main()
