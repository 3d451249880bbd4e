// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The 3-D plane model for robust/ransac.hpp: three points span the plane, the residual is the
/// point's distance to it, the refit is the total-least-squares plane of the inliers
/// (core/plane.hpp fit_plane).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/plane.hpp"
#include "doorgeom/core/types.hpp"

namespace doorgeom {

/// RANSAC estimator of a plane through the points `indices` of `cloud` (non-owning; item k is
/// cloud[indices[k]]). `scratch` holds the inlier points during a refit.
struct plane_estimator {
  using model_type = plane3f;
  static constexpr std::size_t sample_size = 3;
  cloud_view cloud;
  const index_t* indices = nullptr;
  std::size_t count = 0;
  std::vector<Eigen::Vector3f>* scratch = nullptr;

  std::size_t size() const noexcept { return count; }
  bool fit_minimal(const index_t* s, model_type& out) const {
    const auto pl =
        plane3f::through(cloud[indices[s[0]]], cloud[indices[s[1]]], cloud[indices[s[2]]]);
    if (!pl) return false;
    out = *pl;
    return true;
  }
  double residual(const model_type& m, std::size_t i) const noexcept {
    return static_cast<double>(m.distance(cloud[indices[i]]));
  }
  bool refit(const index_t* inliers, std::size_t n, model_type& out) const {
    scratch->clear();
    for (std::size_t k = 0; k < n; ++k) scratch->push_back(cloud[indices[inliers[k]]]);
    const auto fit = fit_plane<float>(scratch->begin(), scratch->end());
    if (!fit) return false;
    out = fit->model;
    return true;
  }
};

}  // namespace doorgeom
