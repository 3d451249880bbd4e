// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// fit_articulation: the joint of a tracked point trajectory (doorgeom's extension of
/// teaching-doors-drawers-ddd beyond its §IV-B, which fits the joint of a planar moving part).
///
/// Three models, each fitted by least squares to the points q_1 .. q_n:
/// - rigid: the point does not move; the centroid, residual |q_i - c|.
/// - prismatic: a line (total least squares: centroid and principal direction of the scatter,
///   as the drawer pull direction of articulation/integrate.hpp); residual = distance to the
///   line; range = the extent of the projections (m).
/// - revolute: a circle in a plane (§II: a door point moves on a circle about the joint axis).
///   The plane by total least squares (normal = the axis direction), the circle in it by the
///   algebraic (Kasa) fit refined by Gauss-Newton on the geometric distance; residual = distance
///   to the circle in 3-D, sqrt(out-of-plane^2 + (|in-plane offset| - radius)^2); range = the
///   swept angle (rad), unwrapped along the track.
/// The model with the smallest Bayesian information criterion wins:
///   BIC = 3 n ln(max(RSS / (3 n), sigma_0^2)) + k ln(3 n),
/// with k = 3 (rigid), 5 (prismatic), 7 (revolute) free parameters and sigma_0 =
/// `noise_floor_m` (a floor keeps exact synthetic tracks from comparing ln 0). A revolute fit
/// whose radius exceeds `max_radius_m` is not taken (a nearly straight arc is prismatic).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "doorgeom/core/check.hpp"

namespace doorgeom {

enum class joint_kind { rigid, prismatic, revolute };

inline const char* to_string(joint_kind k) noexcept {
  return k == joint_kind::rigid ? "rigid" : (k == joint_kind::prismatic ? "prismatic" : "revolute");
}

/// Parameters of fit_articulation.
struct fit_articulation_params {
  double noise_floor_m = 0.002;      ///< sigma_0, smallest residual rms the BIC believes, m
  double max_radius_m = 5.0;         ///< revolute fits with a larger radius are not taken, m
  int gauss_newton_iterations = 20;  ///< circle refinement steps (bounded work)

  void validate() const {
    DOORGEOM_CHECK(std::isfinite(noise_floor_m) && noise_floor_m > 0,
                   "fit_articulation_params.noise_floor_m must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(max_radius_m) && max_radius_m > 0,
                   "fit_articulation_params.max_radius_m must be finite and > 0");
    DOORGEOM_CHECK(gauss_newton_iterations >= 0 && gauss_newton_iterations <= 1000,
                   "fit_articulation_params.gauss_newton_iterations must be in [0, 1000]");
  }
};

/// One fitted model.
struct joint_fit {
  bool found = false;
  joint_kind kind = joint_kind::rigid;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();      ///< centroid, line point or circle centre
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< line direction or axis (unit; 0 rigid)
  double radius_m = 0;                                  ///< circle radius (revolute), 0 otherwise
  double range = 0;  ///< extent along the line (m) or swept angle (rad)
  double rms_m = 0;  ///< root mean square residual, m
  double bic = std::numeric_limits<double>::infinity();
};

/// The result: the chosen model and each candidate.
struct fit_articulation_result {
  bool found = false;  ///< at least 3 finite points
  joint_fit best;
  joint_fit rigid, prismatic, revolute;
};

namespace detail {

inline double joint_bic(double rss, std::size_t n, int k, double floor_m) {
  const double m = 3.0 * double(n);
  return m * std::log(std::max(rss / m, floor_m * floor_m)) + double(k) * std::log(m);
}

/// Centroid and scatter eigen-decomposition (eigenvalues increasing).
inline void scatter(const std::vector<Eigen::Vector3d>& q, Eigen::Vector3d& c,
                    Eigen::Matrix3d& vecs, Eigen::Vector3d& vals) {
  c.setZero();
  for (const auto& p : q) c += p;
  c /= double(q.size());
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (const auto& p : q) S.noalias() += (p - c) * (p - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
  vecs = es.eigenvectors();
  vals = es.eigenvalues();
}

/// Circle through 2-D points: Kasa's algebraic fit, then Gauss-Newton on sum (|p - c| - R)^2.
inline bool fit_circle_2d(const std::vector<Eigen::Vector2d>& p, int iterations, Eigen::Vector2d& c,
                          double& R) {
  // Kasa: x^2 + y^2 + D x + E y + F = 0 in least squares.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& v : p) mean += v;
  mean /= double(p.size());
  for (const auto& v0 : p) {
    const Eigen::Vector2d v = v0 - mean;
    const Eigen::Vector3d a(v.x(), v.y(), 1.0);
    A.noalias() += a * a.transpose();
    b += a * (-(v.squaredNorm()));
  }
  Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
  if (lu.rank() < 3) return false;
  const Eigen::Vector3d s = lu.solve(b);
  c = Eigen::Vector2d(-0.5 * s.x(), -0.5 * s.y());
  const double r2 = c.squaredNorm() - s.z();
  if (!(r2 > 0)) return false;
  R = std::sqrt(r2);
  for (int it = 0; it < iterations; ++it) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (const auto& v0 : p) {
      const Eigen::Vector2d d = (v0 - mean) - c;
      const double len = d.norm();
      if (len < 1e-12) continue;
      const Eigen::Vector3d J(-d.x() / len, -d.y() / len, -1.0);
      const double r = len - R;
      JtJ.noalias() += J * J.transpose();
      Jtr += J * r;
    }
    Eigen::FullPivLU<Eigen::Matrix3d> lu2(JtJ);
    if (lu2.rank() < 3) break;
    const Eigen::Vector3d step = lu2.solve(-Jtr);
    c += step.head<2>();
    R += step.z();
    if (step.norm() < 1e-12) break;
  }
  c += mean;
  R = std::abs(R);
  return std::isfinite(R) && c.allFinite();
}

}  // namespace detail

/// Fits rigid, prismatic and revolute joints to the trajectory `points` (one tracked point, in
/// order) and chooses one by BIC (see the file comment). Non-finite points are skipped; fewer than
/// 3 finite points give found = false.
[[nodiscard]] inline fit_articulation_result fit_articulation(
    const std::vector<Eigen::Vector3d>& points, const fit_articulation_params& params = {}) {
  params.validate();
  fit_articulation_result out;
  std::vector<Eigen::Vector3d> q;
  q.reserve(points.size());
  for (const auto& p : points)
    if (p.allFinite()) q.push_back(p);
  const std::size_t n = q.size();
  if (n < 3) return out;
  out.found = true;
  Eigen::Vector3d c, vals;
  Eigen::Matrix3d vecs;
  detail::scatter(q, c, vecs, vals);
  // rigid
  {
    double rss = 0;
    for (const auto& p : q) rss += (p - c).squaredNorm();
    joint_fit& f = out.rigid;
    f.found = true;
    f.kind = joint_kind::rigid;
    f.point = c;
    f.rms_m = std::sqrt(rss / double(n));
    f.bic = detail::joint_bic(rss, n, 3, params.noise_floor_m);
  }
  // prismatic: the principal direction
  {
    const Eigen::Vector3d d = vecs.col(2);
    double rss = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : q) {
      const double t = d.dot(p - c);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
      rss += ((p - c) - t * d).squaredNorm();
    }
    joint_fit& f = out.prismatic;
    f.found = vals(2) > 0;
    f.kind = joint_kind::prismatic;
    f.point = c;
    // direction from the first to the last point of the track
    f.direction = d.dot(q.back() - q.front()) < 0 ? Eigen::Vector3d(-d) : d;
    f.range = hi - lo;
    f.rms_m = std::sqrt(rss / double(n));
    f.bic = f.found ? detail::joint_bic(rss, n, 5, params.noise_floor_m)
                    : std::numeric_limits<double>::infinity();
  }
  // revolute: plane normal = smallest scatter direction, circle in the plane
  {
    const Eigen::Vector3d nrm = vecs.col(0), e1 = vecs.col(2), e2 = nrm.cross(e1);
    std::vector<Eigen::Vector2d> p2(n);
    for (std::size_t i = 0; i < n; ++i) p2[i] = Eigen::Vector2d(e1.dot(q[i] - c), e2.dot(q[i] - c));
    Eigen::Vector2d cc;
    double R = 0;
    joint_fit& f = out.revolute;
    f.kind = joint_kind::revolute;
    if (detail::fit_circle_2d(p2, params.gauss_newton_iterations, cc, R) &&
        R <= params.max_radius_m) {
      double rss = 0, swept = 0, prev = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d d = p2[i] - cc;
        const double h = nrm.dot(q[i] - c);
        rss += h * h + (d.norm() - R) * (d.norm() - R);
        const double a = std::atan2(d.y(), d.x());
        if (i > 0) {
          double da = a - prev;
          while (da > M_PI) da -= 2 * M_PI;
          while (da < -M_PI) da += 2 * M_PI;
          swept += da;
        }
        prev = a;
      }
      f.found = true;
      f.point = c + cc.x() * e1 + cc.y() * e2;
      // right-handed about the axis in the direction of motion
      f.direction = swept < 0 ? Eigen::Vector3d(-nrm) : nrm;
      f.radius_m = R;
      f.range = std::abs(swept);
      f.rms_m = std::sqrt(rss / double(n));
      f.bic = detail::joint_bic(rss, n, 7, params.noise_floor_m);
    }
  }
  out.best = out.rigid;
  if (out.prismatic.found && out.prismatic.bic < out.best.bic) out.best = out.prismatic;
  if (out.revolute.found && out.revolute.bic < out.best.bic) out.best = out.revolute;
  return out;
}

}  // namespace doorgeom
