# SPDX-License-Identifier: BSD-3-Clause
"""doorgeom's segment distances (include/doorgeom/segments/dbscan.hpp), written again in NumPy from
their definitions, as dense n x n matrices for scikit-learn's DBSCAN(metric="precomputed").

S is an (n, 4) array of segments x1 y1 x2 y2. Infinite distances become BIG (scikit-learn's
precomputed metric wants finite values); any value > eps works the same."""
import numpy as np

BIG = 1e30


def _foot_distance(px, py, S):
    """f(p, s) for the points (px, py) of shape (n,) against every segment of S: (n_points, n_segs)."""
    ax, ay, bx, by = (S[:, k][None, :] for k in range(4))
    dx, dy = bx - ax, by - ay
    len2 = dx * dx + dy * dy
    wx, wy = px[:, None] - ax, py[:, None] - ay
    t = wx * dx + wy * dy
    d = np.abs(dx * wy - dy * wx) / np.sqrt(len2)
    return np.where((t >= 0) & (t <= len2), d, np.inf)


def standard(S):
    """D_perp: smallest perpendicular distance from one segment's line to an endpoint of the other
    whose perpendicular foot lies on the segment; inf if none."""
    fa = _foot_distance(S[:, 0], S[:, 1], S)  # [i, j] = f(i.a, j)
    fb = _foot_distance(S[:, 2], S[:, 3], S)
    m = np.minimum(fa, fb)
    return np.minimum(m, m.T)


def modified(S, max_angle_deg=10.0):
    """D_mod: inf beyond the angle gate, else min(D_perp, Manhattan of the facing endpoints in the
    axes of the two directions' bisector)."""
    d = S[:, 2:4] - S[:, 0:2]
    u = d / np.linalg.norm(d, axis=1)[:, None]
    dot = u @ u.T
    cross = u[:, 0][:, None] * u[:, 1][None, :] - u[:, 1][:, None] * u[:, 0][None, :]
    theta = np.arctan2(np.abs(cross), np.abs(dot))
    sign = np.where(dot < 0, -1.0, 1.0)
    bx = u[:, 0][:, None] + sign * u[:, 0][None, :]
    by = u[:, 1][:, None] + sign * u[:, 1][None, :]
    nrm = np.hypot(bx, by)
    bx, by = bx / nrm, by / nrm
    man = np.full(dot.shape, np.inf)
    for p in (S[:, 0:2], S[:, 2:4]):
        for q in (S[:, 0:2], S[:, 2:4]):
            ex = p[:, 0][:, None] - q[:, 0][None, :]
            ey = p[:, 1][:, None] - q[:, 1][None, :]
            man = np.minimum(man, np.abs(ex * bx + ey * by) + np.abs(-ex * by + ey * bx))
    out = np.minimum(standard(S), man)
    out[theta > np.deg2rad(max_angle_deg)] = np.inf
    return out


def finite(D):
    return np.where(np.isfinite(D), D, BIG)
