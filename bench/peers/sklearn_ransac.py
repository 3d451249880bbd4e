# SPDX-License-Identifier: BSD-3-Clause
"""RANSAC line prototypes: doorgeom's fit_line_prototype vs scikit-learn's RANSACRegressor (the
thesis' §4.2.5 implementation) on the same interpolated points of one cluster (written by
doorgeom_bench): residual_threshold 1 px, max_trials 1000, stop_probability 0.99 (doorgeom's
defaults). RANSACRegressor models y = f(x); on the vertical cluster it cannot represent the line
(the report shows what it does). doorgeom's time includes interpolating the points.

Usage: /usr/bin/python3 sklearn_ransac.py PATH/TO/doorgeom_bench"""
import os
import sys
import warnings

import numpy as np
from sklearn.linear_model import RANSACRegressor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

peer_dir, times = common.run_bench(sys.argv[1], "bm_ransac_prototype_cluster")
print("| cluster | points | doorgeom | sklearn RANSACRegressor | ratio | sklearn result |")
print("|---|---|---|---|---|---|")
for deg in (0, 90):
    P = np.loadtxt(os.path.join(peer_dir, f"ransac_points_{deg}.txt"), ndmin=2)

    def fit():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                return RANSACRegressor(residual_threshold=1.0, max_trials=1000,
                                       stop_probability=0.99, random_state=0).fit(
                                           P[:, :1], P[:, 1])
            except ValueError as e:  # no valid consensus set
                return e

    t_fit, ref = common.best_time(fit, repeat=5)
    if isinstance(ref, Exception):
        result = f"fails: {str(ref)[:60]}"
    else:
        slope = float(ref.estimator_.coef_[0])
        ang = np.degrees(np.arctan(slope))
        result = (f"slope angle {ang:.2f} deg (truth {deg}), "
                  f"{int(ref.inlier_mask_.sum())}/{len(P)} inliers")
    t_ours = times[f"bm_ransac_prototype_cluster/{deg}"]
    print(f"| {deg} deg | {len(P)} | {t_ours * 1e6:.1f} us | {t_fit * 1e3:.2f} ms | "
          f"{t_fit / t_ours:.0f}x | {result} |")
