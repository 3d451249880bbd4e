// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Joint-axis pieces of teaching-doors-drawers-ddd §IV-B (used by articulation/integrate.hpp):
/// - z_axis_candidate: the unit vector perpendicular to the plane spanned by the x-axes of two
///   MPHs' S_B (the z-axis of S_A is perpendicular to x_B in every door state);
/// - mppi: the moving part plane intersection, the point where the line in which the yz-planes
///   of two S_B meet crosses the plane Pi through the camera origin perpendicular to z;
/// - fit_joint_axis: p and r_x minimizing E(p, r_x) = sum_i (delta(h_i, p) - r_x)^2 with
///   delta(h_i, p) = x_i~^T (c_i~ - p), x_i~ and c_i~ the projections of x_B,i and the origin of
///   S_B,i onto Pi. Rule chosen: x_i~ is normalised after the projection, so that delta is a
///   distance. E is quadratic in q = (p_1, p_2, r_x) (p = p_1 e_1 + p_2 e_2 in a basis of Pi),
///   so the minimizer solves the 3x3 normal equations; it is unique when the projected x-axes
///   take at least three different directions (else `found` is false).
/// - greedy_clusters, the clustering used for z-axis candidates (on the sphere, sign-invariant),
///   MPPIs (in 3-D) and face distances (1-D). The paper does not say which clustering it uses;
///   doorgeom's rule: among the unassigned items, the one with the most unassigned neighbours
///   (items within the threshold, itself included; ties by lowest index) founds a cluster made of
///   those neighbours; repeated until the densest item has fewer than `min_size` neighbours.
///   Cluster centres are the members' means (for directions: sign-aligned with the founder,
///   normalised).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace doorgeom {

/// z-axis candidate of two MPH x-axes (unit, z.y <= 0: towards the camera's up); false when the
/// axes are closer than `min_angle_rad` (or opposite within it).
inline bool z_axis_candidate(const Eigen::Vector3d& x_i, const Eigen::Vector3d& x_j,
                             double min_angle_rad, Eigen::Vector3d& z) {
  const Eigen::Vector3d c = x_i.normalized().cross(x_j.normalized());
  if (!(c.norm() >= std::sin(min_angle_rad))) return false;
  z = c.normalized();
  if (z.y() > 0) z = -z;
  return true;
}

/// MPPI of two MPHs (origins c_i, c_j and x-axes x_i, x_j of S_B) on the plane Pi through the
/// camera origin with normal z; false when the three planes do not meet in one point.
inline bool mppi(const Eigen::Vector3d& c_i, const Eigen::Vector3d& x_i, const Eigen::Vector3d& c_j,
                 const Eigen::Vector3d& x_j, const Eigen::Vector3d& z, Eigen::Vector3d& point) {
  Eigen::Matrix3d A;
  A.row(0) = x_i.transpose();
  A.row(1) = x_j.transpose();
  A.row(2) = z.transpose();
  const double det = A.determinant();
  if (!(std::abs(det) > 1e-9)) return false;
  point = A.inverse() * Eigen::Vector3d(x_i.dot(c_i), x_j.dot(c_j), 0.0);
  return point.allFinite();
}

/// Result of fit_joint_axis.
struct joint_axis_fit {
  bool found = false;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< the axis' point on Pi
  double r_x = 0;                               ///< signed distance of the yz-planes from the axis
  double cost = 0;                              ///< E(p, r_x) at the minimum, m^2
};

/// delta(h, p) = x~^T (c~ - p) (§IV-B), with x~ normalised (see the file comment).
inline double joint_delta(const Eigen::Vector3d& c, const Eigen::Vector3d& x,
                          const Eigen::Vector3d& z, const Eigen::Vector3d& p) {
  Eigen::Vector3d xt = x - x.dot(z) * z;
  const double n = xt.norm();
  if (!(n > 0)) return 0;
  xt /= n;
  const Eigen::Vector3d ct = c - c.dot(z) * z;
  return xt.dot(ct - p);
}

/// E(p, r_x) (§IV-B).
inline double joint_cost(const std::vector<Eigen::Vector3d>& c,
                         const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& z,
                         const Eigen::Vector3d& p, double r_x) {
  double e = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double d = joint_delta(c[i], x[i], z, p) - r_x;
    e += d * d;
  }
  return e;
}

/// The closed-form minimizer of E(p, r_x) over p in Pi and r_x (see the file comment).
inline joint_axis_fit fit_joint_axis(const std::vector<Eigen::Vector3d>& c,
                                     const std::vector<Eigen::Vector3d>& x,
                                     const Eigen::Vector3d& z) {
  joint_axis_fit f;
  if (c.size() != x.size() || c.size() < 3) return f;
  const Eigen::Vector3d zn = z.normalized();
  Eigen::Vector3d e1 = zn.unitOrthogonal(), e2 = zn.cross(e1);
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < c.size(); ++i) {
    Eigen::Vector3d xt = x[i] - x[i].dot(zn) * zn;
    const double n = xt.norm();
    if (!(n > 1e-9)) continue;
    xt /= n;
    const Eigen::Vector3d ct = c[i] - c[i].dot(zn) * zn;
    // residual: x~.c~ - (x~.e1) p1 - (x~.e2) p2 - r_x
    const Eigen::Vector3d a(xt.dot(e1), xt.dot(e2), 1.0);
    AtA.noalias() += a * a.transpose();
    Atb += a * xt.dot(ct);
  }
  Eigen::FullPivLU<Eigen::Matrix3d> lu(AtA);
  lu.setThreshold(1e-9);
  if (lu.rank() < 3) return f;
  const Eigen::Vector3d q = lu.solve(Atb);
  f.found = q.allFinite();
  f.p = q(0) * e1 + q(1) * e2;
  f.r_x = q(2);
  f.cost = joint_cost(c, x, zn, f.p, f.r_x);
  return f;
}

/// Densest-first greedy clustering of n items (see the file comment): `near(i, j)` tells
/// whether two items are within the threshold. labels[i] = cluster or -1; returns the count.
template <class Near>
inline int greedy_clusters(std::size_t n, Near&& near, std::size_t min_size,
                           std::vector<int>& labels, std::vector<std::size_t>& counts) {
  labels.assign(n, -1);
  counts.assign(n, 0);
  int clusters = 0;
  for (;;) {
    std::size_t best = n, best_c = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (labels[i] >= 0) continue;
      std::size_t c = 0;
      for (std::size_t j = 0; j < n; ++j)
        if (labels[j] < 0 && (j == i || near(i, j))) ++c;
      counts[i] = c;
      if (c > best_c) {
        best_c = c;
        best = i;
      }
    }
    if (best == n || best_c < std::max<std::size_t>(min_size, 1)) break;
    for (std::size_t j = 0; j < n; ++j)
      if (labels[j] < 0 && (j == best || near(best, j))) labels[j] = clusters;
    ++clusters;
  }
  return clusters;
}

/// Sign-aligned mean direction of the members of cluster `label` (aligned with the first).
inline Eigen::Vector3d cluster_direction(const std::vector<Eigen::Vector3d>& d,
                                         const std::vector<int>& labels, int label) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero(), ref = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (labels[i] != label) continue;
    if (ref.isZero()) ref = d[i];
    s += d[i].dot(ref) < 0 ? Eigen::Vector3d(-d[i]) : d[i];
  }
  return s.norm() > 0 ? Eigen::Vector3d(s.normalized()) : s;
}

/// Mean of the values `v` of each cluster 0, 1, ... k - 1 of `labels`, in label order, at most
/// `max_count` of them (every cluster has at least one member).
inline void cluster_means(const std::vector<double>& v, const std::vector<int>& labels, int k,
                          std::size_t max_count, std::vector<double>& out) {
  out.clear();
  for (int c = 0; c < k && out.size() < max_count; ++c) {
    double s = 0;
    std::size_t m = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (labels[i] == c) {
        s += v[i];
        ++m;
      }
    out.push_back(s / double(m));
  }
}

/// Centres of the 1-D clusters of `v` (greedy_clusters with |v_i - v_j| <= radius), sorted.
inline void cluster_values(const std::vector<double>& v, double radius, std::size_t min_size,
                           std::vector<double>& centres, std::vector<int>& labels,
                           std::vector<std::size_t>& counts) {
  const int k = greedy_clusters(
      v.size(), [&](std::size_t i, std::size_t j) { return std::abs(v[i] - v[j]) <= radius; },
      min_size, labels, counts);
  cluster_means(v, labels, k, v.size(), centres);
  std::sort(centres.begin(), centres.end());
}

}  // namespace doorgeom
