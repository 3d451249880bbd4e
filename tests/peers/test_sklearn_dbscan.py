# SPDX-License-Identifier: BSD-3-Clause
"""doorgeom's DBSCAN labels against scikit-learn's, on points (2-D, 3-D; Euclidean) and on
segments (DBSCAN(metric="precomputed") on the standard and modified segment distances, written
again in NumPy in bench/peers/segment_distance.py). Labels must be identical -- doorgeom numbers
clusters and breaks border ties in scikit-learn's order -- which implies equal up to relabelling;
both are reported. Core flags must match core_sample_indices_.

Usage: test_sklearn_dbscan.py PATH_TO_doorgeom_peer_dump. Exits 77 (skipped) without sklearn."""
import os
import subprocess
import sys

try:
    import numpy as np
    from sklearn.cluster import DBSCAN
except ImportError:
    print("python3-sklearn / python3-numpy not installed: scikit-learn DBSCAN check skipped")
    sys.exit(77)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench",
                                "peers"))
import segment_distance  # noqa: E402


def run(args):
    out = subprocess.run([sys.argv[1]] + [str(a) for a in args], check=True, capture_output=True,
                         text=True).stdout
    return np.loadtxt(out.splitlines(), ndmin=2)


def same_partition(a, b):
    """Equal up to a bijective relabelling of clusters, noise (-1) kept as noise."""
    if len(a) != len(b) or np.any((a < 0) != (b < 0)):
        return False
    pairs = set(zip(a[a >= 0].tolist(), b[b >= 0].tolist()))
    return len(pairs) == len({p[0] for p in pairs}) == len({p[1] for p in pairs})


failures = 0


def check(name, labels, core, ref):
    global failures
    exact = np.array_equal(labels, ref.labels_)
    relabel = same_partition(labels, ref.labels_)
    ref_core = np.zeros(len(labels), dtype=bool)
    ref_core[ref.core_sample_indices_] = True
    core_ok = np.array_equal(core.astype(bool), ref_core)
    n_clusters = int(labels.max()) + 1 if len(labels) else 0
    print(f"{name}: n={len(labels)} clusters={n_clusters} noise={int(np.sum(labels < 0))} "
          f"identical={exact} up_to_relabelling={relabel} core_equal={core_ok}")
    if not (exact and relabel and core_ok):
        failures += 1
        bad = np.nonzero(labels != ref.labels_)[0][:5]
        print(f"  first differences at {bad.tolist()}: doorgeom {labels[bad].tolist()} "
              f"sklearn {ref.labels_[bad].tolist()}")


for dim in (2, 3):
    for seed, eps, min_pts in ((1, 0.5, 5), (2, 0.8, 10), (3, 0.3, 3), (4, 1.2, 1)):
        data = run(["dbscan_points", dim, 4000, seed, eps, min_pts])
        X, labels, core = data[:, :dim], data[:, dim].astype(int), data[:, dim + 1].astype(int)
        ref = DBSCAN(eps=eps, min_samples=min_pts).fit(X)
        check(f"points {dim}-D seed {seed} eps {eps} min_pts {min_pts}", labels, core, ref)

for kind, n in (("scenes", 1500), ("random", 1500)):
    for dist in ("standard", "modified"):
        for seed, eps, min_pts in ((1, 6.0, 2), (2, 3.0, 3), (3, 10.0, 1)):
            data = run(["dbscan_segments", kind, n, seed, eps, min_pts, dist])
            S, labels, core = data[:, :4], data[:, 4].astype(int), data[:, 5].astype(int)
            D = getattr(segment_distance, dist)(S)
            ref = DBSCAN(eps=eps, min_samples=min_pts, metric="precomputed").fit(
                segment_distance.finite(D))
            check(f"segments {kind} {dist} seed {seed} eps {eps} min_pts {min_pts}", labels, core,
                  ref)

print("all equal" if failures == 0 else f"{failures} mismatching runs")
sys.exit(1 if failures else 0)
