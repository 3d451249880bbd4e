# SPDX-License-Identifier: BSD-3-Clause
"""doorgeom's convex-quad IoU against Shapely's on 10 000 random convex quadrilaterals.

Usage: test_shapely_iou.py PATH_TO_doorgeom_peer_dump. Exits 77 (skipped) without Shapely."""
import subprocess
import sys

try:
    from shapely.geometry import Polygon
except ImportError:
    print("python3-shapely not installed: Shapely IoU check skipped")
    sys.exit(77)

N, SEED = 10000, 20261214
out = subprocess.run([sys.argv[1], "iou", str(N), str(SEED)], check=True, capture_output=True,
                     text=True).stdout.splitlines()
assert len(out) == N, f"expected {N} lines, got {len(out)}"
worst, bad, overlapping = 0.0, 0, 0
for line in out:
    v = [float(x) for x in line.split()]
    a = Polygon(list(zip(v[0:8:2], v[1:8:2])))
    b = Polygon(list(zip(v[8:16:2], v[9:16:2])))
    inter = a.intersection(b).area
    ref = inter / (a.area + b.area - inter)
    ours = v[16]
    overlapping += ref > 0
    err = abs(ours - ref) / max(abs(ref), 1e-300) if ref != 0 else abs(ours)
    worst = max(worst, err)
    if not (abs(ours - ref) <= 1e-9 * abs(ref) + 1e-15):
        bad += 1
        if bad <= 5:
            print(f"mismatch: doorgeom {ours!r} shapely {ref!r}: {line}")
print(f"{N} quad pairs ({overlapping} overlapping): worst relative error {worst:.3g}, "
      f"{bad} outside 1e-9")
sys.exit(1 if bad else 0)
