// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Surface normals and curvature by a local plane fit (door-leaf-detection-3d-sensor §III-B:
/// "for each of the points its euclidean local neighborhood is taken into account ... a plane is
/// fitted into this group of points").
///
/// For point p with neighbours N(p) (all points within radius r, p included) the covariance
/// C = 1/|N| sum (q - c)(q - c)^T about the centroid c is decomposed in closed form (the
/// trigonometric solution of the characteristic cubic, then the eigenvector of the smallest
/// eigenvalue lambda_0 as the longest cross product of two rows of C - lambda_0 I). The normal is
/// that eigenvector, oriented towards the sensor (n . (viewpoint - p) >= 0); the curvature is the
/// surface variation lambda_0 / (lambda_0 + lambda_1 + lambda_2) in [0, 1/3] (as PCL's).
/// Points with fewer than `min_neighbours` neighbours, or whose neighbourhood is a line or a
/// single repeated point, get a NaN normal and curvature +infinity (never a seed, never grown).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/cloud/neighbours.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/constants.hpp"

namespace doorgeom {

/// Parameters of estimate_normals (§III-B). The paper gives no radius; it warns that large
/// neighbourhoods over-smooth and small ones are noisy. 0.05 m is 2.5 voxels at the default leaf.
struct normal_params {
  float radius = 0.05f;                              ///< r, neighbourhood radius, metres (§III-B)
  std::size_t min_neighbours = 5;                    ///< fewer neighbours: no normal
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();  ///< sensor position; normals face it
};

/// Normals and curvature per input point (NaN normal, +inf curvature where undefined).
struct normals_result {
  std::vector<Eigen::Vector3f> normals;  ///< unit normals towards the viewpoint
  std::vector<float> curvature;          ///< surface variation lambda_0 / sum lambda
  std::size_t valid = 0;                 ///< points with a normal
};

namespace detail {

/// Eigen-decomposition of a symmetric 3x3 matrix in closed form: eigenvalues ascending in
/// `eval`, the unit eigenvector of the smallest in `evec0`. Returns false when the matrix is zero
/// or not finite, or when lambda_0 is not separated (then `evec0` is undefined).
inline bool sym3_smallest(const Eigen::Matrix3d& A, Eigen::Vector3d& eval, Eigen::Vector3d& evec0) noexcept {
  const double scale = A.cwiseAbs().maxCoeff();
  if (!(scale > 0.0) || !std::isfinite(scale)) return false;
  const Eigen::Matrix3d M = A / scale;
  const double p1 = M(0, 1) * M(0, 1) + M(0, 2) * M(0, 2) + M(1, 2) * M(1, 2);
  const double q = M.trace() / 3.0;
  if (p1 <= 1e-30) {  // diagonal
    eval << M(0, 0), M(1, 1), M(2, 2);
    int i0 = 0;
    for (int i = 1; i < 3; ++i)
      if (eval[i] < eval[i0]) i0 = i;
    std::sort(eval.data(), eval.data() + 3);
    evec0 = Eigen::Vector3d::Unit(i0);
    eval *= scale;
    return eval[1] > eval[0];
  }
  const double p2 = (M(0, 0) - q) * (M(0, 0) - q) + (M(1, 1) - q) * (M(1, 1) - q) +
                    (M(2, 2) - q) * (M(2, 2) - q) + 2.0 * p1;
  const double p = std::sqrt(p2 / 6.0);
  const Eigen::Matrix3d B = (M - q * Eigen::Matrix3d::Identity()) / p;
  const double r = std::clamp(B.determinant() / 2.0, -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  const double l2 = q + 2.0 * p * std::cos(phi);
  const double l0 = q + 2.0 * p * std::cos(phi + 2.0943951023931954923);  // + 2 pi / 3
  const double l1 = 3.0 * q - l0 - l2;
  eval << l0, l1, l2;
  const Eigen::Matrix3d D = M - l0 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d c01 = D.row(0).cross(D.row(1)).transpose();
  const Eigen::Vector3d c02 = D.row(0).cross(D.row(2)).transpose();
  const Eigen::Vector3d c12 = D.row(1).cross(D.row(2)).transpose();
  const double n01 = c01.squaredNorm(), n02 = c02.squaredNorm(), n12 = c12.squaredNorm();
  Eigen::Vector3d v = c01;
  double best = n01;
  if (n02 > best) { v = c02; best = n02; }
  if (n12 > best) { v = c12; best = n12; }
  eval *= scale;
  if (!(best > 1e-24)) return false;
  evec0 = v / std::sqrt(best);
  return true;
}

/// Normal and curvature from the accumulated moments of a neighbourhood, relative to `ref`.
inline void normal_from_moments(const Eigen::Vector3d& s1, const Eigen::Matrix3d& s2, std::size_t n,
                                const Eigen::Vector3f& p, const Eigen::Vector3f& viewpoint,
                                Eigen::Vector3f& normal, float& curvature) noexcept {
  const double w = 1.0 / static_cast<double>(n);
  const Eigen::Vector3d m = s1 * w;
  const Eigen::Matrix3d C = s2 * w - m * m.transpose();
  Eigen::Vector3d ev, v;
  normal = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  curvature = std::numeric_limits<float>::infinity();
  if (!sym3_smallest(C, ev, v)) return;
  const double total = ev.sum();
  if (!(total > 0.0) || !(ev[1] > constants<double>::tolerance() * total)) return;  // line
  Eigen::Vector3f nf = v.cast<float>();
  if (nf.dot(viewpoint - p) < 0.0f) nf = -nf;
  normal = nf;
  curvature = static_cast<float>(std::max(0.0, ev[0]) / total);
}

}  // namespace detail

/// Scratch of the cell-batched normal pass.
struct normals_scratch {
  std::vector<std::uint32_t> cand;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
};

/// Normals and curvature of every point of `cloud` (§III-B) using the neighbour index `index`
/// built over the same cloud, and, when `graph` is not null, the radius graph of `graph_radius`
/// (<= params.radius) in the same pass (the region growing's neighbourhoods). Writes into `out`
/// (reusing its memory) and returns it.
inline const normals_result& estimate_normals(const cloud_view& cloud, const grid_index& index,
                                              const normal_params& params, normals_result& out,
                                              neighbour_graph* graph, float graph_radius,
                                              normals_scratch& scratch) {
  DOORGEOM_CHECK(std::isfinite(params.radius) && params.radius > 0.0f,
                 "estimate_normals: radius must be finite and > 0");
  DOORGEOM_CHECK(index.size() <= cloud.size(), "estimate_normals: index must be built over cloud");
  DOORGEOM_CHECK(!graph || (graph_radius >= 0.0f && graph_radius <= params.radius),
                 "estimate_normals: graph_radius must be in [0, radius]");
  const std::size_t n = cloud.size();
  out.normals.assign(n, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  out.curvature.assign(n, std::numeric_limits<float>::infinity());
  out.valid = 0;
  scratch.pairs.clear();
  const std::size_t min_n = std::max<std::size_t>(3, params.min_neighbours);
  const float r2 = params.radius * params.radius;
  const float g2 = graph_radius * graph_radius;
  index.for_each_cell_block(params.radius, scratch.cand, [&](std::uint32_t b, std::uint32_t e,
                                                              const std::vector<std::uint32_t>& cand) {
    for (std::uint32_t j = b; j < e; ++j) {
      const Eigen::Vector3f p = index.sorted_point(j);
      const std::uint32_t i = index.sorted_index(j);
      // Moments relative to p in float (coordinates are within the radius), eigen in double.
      float s[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
      std::size_t cnt = 0;
      float fc = 0;
      for (const std::uint32_t k : cand) {  // branch-free accumulation
        const Eigen::Vector3f d = index.sorted_point(k) - p;
        const float d2 = d.squaredNorm();
        const float w = d2 <= r2 ? 1.0f : 0.0f;
        const float wx = w * d.x(), wy = w * d.y(), wz = w * d.z();
        s[0] += wx; s[1] += wy; s[2] += wz;
        s[3] += wx * d.x(); s[4] += wx * d.y(); s[5] += wx * d.z();
        s[6] += wy * d.y(); s[7] += wy * d.z(); s[8] += wz * d.z();
        fc += w;
      }
      cnt = static_cast<std::size_t>(fc);
      if (graph)
        for (const std::uint32_t k : cand)
          if (k != j && (index.sorted_point(k) - p).squaredNorm() <= g2)
            scratch.pairs.emplace_back(i, index.sorted_index(k));
      if (cnt < min_n) continue;
      const Eigen::Vector3d s1(s[0], s[1], s[2]);
      Eigen::Matrix3d s2;
      s2 << s[3], s[4], s[5], s[4], s[6], s[7], s[5], s[7], s[8];
      detail::normal_from_moments(s1, s2, cnt, p, params.viewpoint, out.normals[i], out.curvature[i]);
      if (std::isfinite(out.curvature[i])) ++out.valid;
    }
  });
  if (graph) {
    auto& g = *graph;
    g.offsets.assign(n + 1, 0);
    for (const auto& pr : scratch.pairs) ++g.offsets[pr.first + 1];
    for (std::size_t i = 0; i < n; ++i) g.offsets[i + 1] += g.offsets[i];
    g.indices.resize(scratch.pairs.size());
    scratch.cand.assign(g.offsets.begin(), g.offsets.end() - 1);
    for (const auto& pr : scratch.pairs) g.indices[scratch.cand[pr.first]++] = pr.second;
    for (std::size_t i = 0; i < n; ++i)
      std::sort(g.indices.begin() + g.offsets[i], g.indices.begin() + g.offsets[i + 1]);
  }
  return out;
}

/// Normals and curvature of every point of `cloud` using an index built over it (no graph).
inline const normals_result& estimate_normals(const cloud_view& cloud, const grid_index& index,
                                              const normal_params& params, normals_result& out) {
  normals_scratch scratch;
  return estimate_normals(cloud, index, params, out, nullptr, 0.0f, scratch);
}

/// Caller-owned scratch for the self-indexing estimate_normals.
struct normals_workspace {
  grid_index index;
  normals_scratch scratch;
  normals_result result;
};

/// Normals and curvature of `cloud` (§III-B); builds a grid of cell = radius in `ws`.
inline const normals_result& estimate_normals(const cloud_view& cloud, const normal_params& params,
                                              normals_workspace& ws) {
  DOORGEOM_CHECK(std::isfinite(params.radius) && params.radius > 0.0f,
                 "estimate_normals: radius must be finite and > 0");
  ws.index.build(cloud, params.radius);
  return estimate_normals(cloud, ws.index, params, ws.result, nullptr, 0.0f, ws.scratch);
}

/// Convenience overload that allocates.
[[nodiscard]] inline normals_result estimate_normals(const cloud_view& cloud,
                                                     const normal_params& params = {}) {
  normals_workspace ws;
  estimate_normals(cloud, params, ws);
  return std::move(ws.result);
}

/// Normals of an organized cloud from image neighbourhoods: the neighbours of pixel (u, v) are
/// the valid points of the (2 half_window + 1)^2 window within `params.radius` of it (no index
/// needed). Same conventions as estimate_normals. Throws when the cloud is not organized.
inline const normals_result& estimate_normals_organized(const cloud_view& cloud, int half_window,
                                                        const normal_params& params,
                                                        normals_result& out) {
  DOORGEOM_CHECK(cloud.is_organized(), "estimate_normals_organized: cloud must be organized");
  DOORGEOM_CHECK(half_window >= 1, "estimate_normals_organized: half_window must be >= 1");
  DOORGEOM_CHECK(std::isfinite(params.radius) && params.radius > 0.0f,
                 "estimate_normals_organized: radius must be finite and > 0");
  const std::size_t n = cloud.size();
  out.normals.assign(n, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  out.curvature.assign(n, std::numeric_limits<float>::infinity());
  out.valid = 0;
  const auto w = static_cast<std::int64_t>(cloud.width()), h = static_cast<std::int64_t>(cloud.height());
  const float r2 = params.radius * params.radius;
  const std::size_t min_n = std::max<std::size_t>(3, params.min_neighbours);
  for (std::int64_t v = 0; v < h; ++v)
    for (std::int64_t u = 0; u < w; ++u) {
      const auto i = static_cast<std::size_t>(v * w + u);
      if (!cloud.is_valid(i)) continue;
      const Eigen::Vector3f p = cloud[i];
      Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
      Eigen::Matrix3d s2 = Eigen::Matrix3d::Zero();
      std::size_t cnt = 0;
      for (std::int64_t y = std::max<std::int64_t>(0, v - half_window); y <= std::min(h - 1, v + half_window); ++y)
        for (std::int64_t x = std::max<std::int64_t>(0, u - half_window); x <= std::min(w - 1, u + half_window); ++x) {
          const auto j = static_cast<std::size_t>(y * w + x);
          const Eigen::Vector3f q = cloud[j];
          if (!std::isfinite(q.x() + q.y() + q.z())) continue;
          const Eigen::Vector3f df = q - p;
          if (df.squaredNorm() > r2) continue;
          const Eigen::Vector3d d = df.cast<double>();
          s1 += d;
          s2.noalias() += d * d.transpose();
          ++cnt;
        }
      if (cnt < min_n) continue;
      detail::normal_from_moments(s1, s2, cnt, p, params.viewpoint, out.normals[i], out.curvature[i]);
      if (std::isfinite(out.curvature[i])) ++out.valid;
    }
  return out;
}

}  // namespace doorgeom
