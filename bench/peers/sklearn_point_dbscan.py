# SPDX-License-Identifier: BSD-3-Clause
"""Point DBSCAN: doorgeom (grid index) vs scikit-learn's DBSCAN (default algorithm: a k-d tree
here) on the same points (written by doorgeom_bench), eps 0.5, min_samples 5. Prints the times,
the ratios and whether the labels are identical.

Usage: /usr/bin/python3 sklearn_point_dbscan.py PATH/TO/doorgeom_bench"""
import os
import sys

import numpy as np
from sklearn.cluster import DBSCAN

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

peer_dir, times = common.run_bench(sys.argv[1], "bm_point_dbscan")
print("| dim | n | doorgeom | sklearn | ratio | labels identical |")
print("|---|---|---|---|---|---|")
for dim in (2, 3):
    for n in (1000, 10000, 100000):
        data = np.loadtxt(os.path.join(peer_dir, f"points{dim}d_{n}.txt"), ndmin=2)
        X, ours = data[:, :dim], data[:, dim].astype(int)
        t_fit, ref = common.best_time(lambda: DBSCAN(eps=0.5, min_samples=5).fit(X))
        t_ours = times[f"bm_point_dbscan_{dim}d/{n}"]
        print(f"| {dim} | {n} | {t_ours * 1e3:.2f} ms | {t_fit * 1e3:.1f} ms | "
              f"{t_fit / t_ours:.1f}x | {np.array_equal(ours, ref.labels_)} |")
