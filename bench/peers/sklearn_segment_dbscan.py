# SPDX-License-Identifier: BSD-3-Clause
"""Segment DBSCAN: doorgeom (indexed) vs scikit-learn's DBSCAN(metric="precomputed") on the same
segments (written by doorgeom_bench) with the same distances (bench/peers/segment_distance.py),
eps 6 px, min_samples 2. Prints the times, the ratios and whether the labels are identical.

Usage: /usr/bin/python3 sklearn_segment_dbscan.py PATH/TO/doorgeom_bench [MAX_N]
(MAX_N, default 5000: the dense n x n matrices of the precomputed metric need ~8 n^2 bytes each.)"""
import os
import sys

import numpy as np
from sklearn.cluster import DBSCAN

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
import segment_distance  # noqa: E402

EPS, MIN_SAMPLES = 6.0, 2
bench = sys.argv[1]
max_n = int(sys.argv[2]) if len(sys.argv) > 2 else 5000
peer_dir, times = common.run_bench(bench, "bm_segment_dbscan_(modified|standard)_indexed")
print("| distance | n | doorgeom indexed | sklearn fit (matrix given) | sklearn matrix + fit | "
      "ratio fit | ratio total | labels identical |")
print("|---|---|---|---|---|---|---|---|")
for dist in ("standard", "modified"):
    for n in (100, 300, 1000, 3000, 10000, 20000):
        if n > max_n:
            continue
        data = np.loadtxt(os.path.join(peer_dir, f"segments_{dist}_{n}.txt"), ndmin=2)
        S, ours = data[:, :4], data[:, 4].astype(int)
        t_matrix, D = common.best_time(lambda: segment_distance.finite(getattr(segment_distance, dist)(S)))
        t_fit, ref = common.best_time(
            lambda: DBSCAN(eps=EPS, min_samples=MIN_SAMPLES, metric="precomputed").fit(D))
        t_ours = times[f"bm_segment_dbscan_{dist}_indexed/{n}"]
        same = np.array_equal(ours, ref.labels_)
        print(f"| {dist} | {n} | {t_ours * 1e3:.3f} ms | {t_fit * 1e3:.2f} ms | "
              f"{(t_matrix + t_fit) * 1e3:.2f} ms | {t_fit / t_ours:.0f}x | "
              f"{(t_matrix + t_fit) / t_ours:.0f}x | {same} |")
