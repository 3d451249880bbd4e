// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The camera behind an organized point cloud, for drawing 3-D results on the cloud's own image
// (doorgeom detect leaf --overlay). Not for the library.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <doorgeom/core/cloud_view.hpp>

namespace doorgeom::tool {

/// The camera of an organized cloud: the 3 x 4 projection P with (u, v, 1) ~ P (x, y, z, 1) for
/// the points at column u, row v, fitted by the direct linear transform (least squares over up to
/// about 4000 valid points on a grid). Works in any frame the cloud was moved to (e.g. a z-up
/// body frame). False when there are too few points or the fit reprojects worse than 1.5 px RMS
/// (the cloud is not one camera's image).
inline bool fit_projection(const doorgeom::cloud_view& c, Eigen::Matrix<double, 3, 4>& P) {
  if (!c.is_organized()) return false;
  const std::size_t w = c.width(), h = c.height();
  const std::size_t step =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(double(w) * double(h) / 4000.0)));
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector2d>> obs;
  for (std::size_t v = step / 2; v < h; v += step)
    for (std::size_t u = step / 2; u < w; u += step) {
      const Eigen::Vector3f p = c.at(u, v);
      if (p.allFinite()) obs.push_back({p.cast<double>(), Eigen::Vector2d(double(u), double(v))});
    }
  if (obs.size() < 12) return false;
  // Normalize points and pixels (Hartley) so that the system is well conditioned.
  Eigen::Vector3d mx = Eigen::Vector3d::Zero();
  Eigen::Vector2d mu = Eigen::Vector2d::Zero();
  for (const auto& o : obs) mx += o.first, mu += o.second;
  mx /= double(obs.size());
  mu /= double(obs.size());
  double sx = 0, su = 0;
  for (const auto& o : obs) sx += (o.first - mx).norm(), su += (o.second - mu).norm();
  sx = sx > 0 ? std::sqrt(3.0) * double(obs.size()) / sx : 1.0;
  su = su > 0 ? std::sqrt(2.0) * double(obs.size()) / su : 1.0;
  // The DLT system's normal matrix: two rows per observation, accumulated (no 2N x 12 matrix).
  Eigen::Matrix<double, 12, 12> M = Eigen::Matrix<double, 12, 12>::Zero();
  for (const auto& o : obs) {
    const Eigen::Vector3d X = (o.first - mx) * sx;
    const Eigen::Vector2d x = (o.second - mu) * su;
    const Eigen::Vector4d Xh(X.x(), X.y(), X.z(), 1.0);
    Eigen::Matrix<double, 12, 1> r;
    r << Xh, Eigen::Vector4d::Zero(), -x.x() * Xh;
    M.noalias() += r * r.transpose();
    r << Eigen::Vector4d::Zero(), Xh, -x.y() * Xh;
    M.noalias() += r * r.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>> eig(M);
  const Eigen::Matrix<double, 12, 1> p = eig.eigenvectors().col(0);  // smallest eigenvalue
  Eigen::Matrix<double, 3, 4> Pn;
  Pn << p.segment<4>(0).transpose(), p.segment<4>(4).transpose(), p.segment<4>(8).transpose();
  Eigen::Matrix3d Tu = Eigen::Matrix3d::Identity();  // pixels -> normalized
  Tu(0, 0) = Tu(1, 1) = su;
  Tu.block<2, 1>(0, 2) = -su * mu;
  Eigen::Matrix4d Tx = Eigen::Matrix4d::Identity();  // points -> normalized
  Tx.block<3, 3>(0, 0) *= sx;
  Tx.block<3, 1>(0, 3) = -sx * mx;
  P = Tu.inverse() * Pn * Tx;
  double sq = 0;
  for (const auto& o : obs) {
    const Eigen::Vector3d q = P * o.first.homogeneous();
    if (!(std::abs(q.z()) > 1e-12)) return false;
    sq += (q.hnormalized() - o.second).squaredNorm();
  }
  return std::sqrt(sq / double(obs.size())) <= 1.5;
}

}  // namespace doorgeom::tool
