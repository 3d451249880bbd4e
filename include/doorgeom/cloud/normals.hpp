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
#include <Eigen/Geometry>  // cross
#include <Eigen/LU>        // determinant

#include "doorgeom/cloud/neighbours.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/detail/cloud_lanes.hpp"

namespace doorgeom {

/// Parameters of estimate_normals (§III-B). The paper gives no radius; it warns that large
/// neighbourhoods over-smooth and small ones are noisy. 0.05 m is 2.5 voxels at the default leaf.
struct normal_params {
  float radius = 0.05f;            ///< r, neighbourhood radius, metres (§III-B)
  std::size_t min_neighbours = 5;  ///< fewer neighbours: no normal
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();  ///< sensor position; normals face it

  /// Throws doorgeom::invalid_argument naming the first field out of range.
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(radius) && radius > 0.0f,
                   "normal_params.radius must be finite and > 0");
    DOORGEOM_CHECK(min_neighbours <= 1'000'000, "normal_params.min_neighbours must be <= 10^6");
    DOORGEOM_CHECK(std::isfinite(viewpoint.x() + viewpoint.y() + viewpoint.z()),
                   "normal_params.viewpoint must be finite");
  }
};

/// Normals and curvature per input point (NaN normal, +inf curvature where undefined).
struct normals_result {
  std::vector<Eigen::Vector3f> normals;  ///< unit normals towards the viewpoint
  std::vector<float> curvature;          ///< surface variation lambda_0 / sum lambda
  std::size_t valid = 0;                 ///< points with a normal
};

namespace detail {

/// Shared tail of the 3x3 solvers: with the eigenvalues of the scaled matrix M in `eval`
/// (smallest first), the unit eigenvector of eval[0] as the largest cross product of two rows of
/// M - eval[0] I, and `eval` scaled back by `scale`; false when lambda_0 is not separated.
inline bool sym3_eigvec(const Eigen::Matrix3d& M, double scale, Eigen::Vector3d& eval,
                        Eigen::Vector3d& evec0) noexcept {
  const Eigen::Matrix3d D = M - eval[0] * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d c01 = D.row(0).cross(D.row(1)).transpose();
  const Eigen::Vector3d c02 = D.row(0).cross(D.row(2)).transpose();
  const Eigen::Vector3d c12 = D.row(1).cross(D.row(2)).transpose();
  const double n01 = c01.squaredNorm(), n02 = c02.squaredNorm(), n12 = c12.squaredNorm();
  Eigen::Vector3d v = c01;
  double best = n01;
  if (n02 > best) {
    v = c02;
    best = n02;
  }
  if (n12 > best) {
    v = c12;
    best = n12;
  }
  eval *= scale;
  if (!(best > 1e-24)) return false;
  evec0 = v / std::sqrt(best);
  return true;
}

/// Eigen-decomposition of a symmetric 3x3 matrix in closed form: eigenvalues ascending in
/// `eval`, the unit eigenvector of the smallest in `evec0`. Returns false when the matrix is zero
/// or not finite, or when lambda_0 is not separated (then `evec0` is undefined).
inline bool sym3_smallest(const Eigen::Matrix3d& A, Eigen::Vector3d& eval,
                          Eigen::Vector3d& evec0) noexcept {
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
  return sym3_eigvec(M, scale, eval, evec0);
}

/// The same for a symmetric positive semi-definite matrix (a covariance), faster: the smallest
/// eigenvalue by Newton's method on the characteristic cubic f(x) = x^3 - c2 x^2 + c1 x - c0
/// from x = 0, where f is increasing and concave below the smallest root, so the iterates rise
/// monotonically to it (quadratically for a simple root: a few steps for the flat neighbourhoods
/// of planes); the other two from the remaining quadratic; the eigenvector as in sym3_smallest.
/// Falls back to sym3_smallest when the matrix is not positive definite enough for that
/// (c1 <= 0, c0 < 0) or Newton has not settled after 24 steps (nearly equal eigenvalues).
inline bool sym3_psd_smallest(const Eigen::Matrix3d& A, Eigen::Vector3d& eval,
                              Eigen::Vector3d& evec0) noexcept {
  const double scale = A.cwiseAbs().maxCoeff();
  if (!(scale > 0.0) || !std::isfinite(scale)) return false;
  const Eigen::Matrix3d M = A * (1.0 / scale);
  const double a = M(0, 0), b = M(1, 1), c = M(2, 2), d = M(0, 1), e = M(1, 2), f = M(0, 2);
  const double c2 = a + b + c;
  const double c1 = (a * b - d * d) + (a * c - f * f) + (b * c - e * e);
  const double c0 = a * (b * c - e * e) - d * (d * c - e * f) + f * (d * e - b * f);
  if (!(c1 > 0.0) || !(c0 >= 0.0)) return sym3_smallest(A, eval, evec0);
  double x = 0.0;
  bool settled = false;
  for (int it = 0; it < 24; ++it) {
    const double fx = ((x - c2) * x + c1) * x - c0;
    const double dfx = (3.0 * x - 2.0 * c2) * x + c1;
    if (!(dfx > 0.0)) break;
    const double nx = x - fx / dfx;
    if (!(nx > x)) {  // no more progress in double: at the root
      settled = true;
      break;
    }
    // A step below 1e-9 of the value: the quadratic convergence leaves an error of the order
    // of its square, below double precision; take it and stop.
    const bool last = nx - x <= 1e-9 * nx;
    x = nx;
    if (last) {
      settled = true;
      break;
    }
  }
  if (!settled) return sym3_smallest(A, eval, evec0);
  const double sum12 = c2 - x, prod12 = std::max(0.0, c1 - x * sum12);
  const double l2 = 0.5 * (sum12 + std::sqrt(std::max(0.0, sum12 * sum12 - 4.0 * prod12)));
  const double l1 = l2 > 0.0 ? prod12 / l2 : 0.0;
  eval << x, l1, l2;
  return sym3_eigvec(M, scale, eval, evec0);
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
  if (!sym3_psd_smallest(C, ev, v)) return;
  const double total = ev.sum();
  if (!(total > 0.0) || !(ev[1] > constants<double>::tolerance() * total)) return;  // line
  Eigen::Vector3f nf = v.cast<float>();
  if (nf.dot(viewpoint - p) < 0.0f) nf = -nf;
  normal = nf;
  curvature = static_cast<float>(std::max(0.0, ev[0]) / total);
}

}  // namespace detail

/// Scratch of the cell-batched normal pass (and of the radius graph built in the same pass).
struct normals_scratch {
  radius_graph_workspace graph;
};

namespace detail {

/// Moments of the candidates of `blk` within r2 of p, relative to p: count, s1 = sum d,
/// s2 = sum d d^T (upper triangle xx xy xz yy yz zz), with d = q - p; also the squared distances
/// of all candidates into d2 (for the graph). Fixed-width lanes over structure-of-arrays
/// candidates (vectorized by the compiler), each lane summed in float (the coordinates are
/// within the radius of p), the lanes added in a fixed order. The padding's NaN coordinates fail
/// the distance test and are masked by selection, never by multiplication.
inline void block_moments(const cell_block& blk, const Eigen::Vector3f& p, float r2, float* d2,
                          float& count, float s[9]) noexcept {
  constexpr std::size_t lanes = cloud_lanes;
  const float px = p.x(), py = p.y(), pz = p.z();
  const float* X = blk.x.data();
  const float* Y = blk.y.data();
  const float* Z = blk.z.data();
  float a[10][lanes];
#ifdef DOORGEOM_CLOUD_VECTOR_EXTENSIONS
  const cloud_vi one = (cloud_vi)(cloud_vf{} + 1.0f);
  cloud_vf v[10] = {};
  for (std::size_t k = 0; k < blk.padded; k += lanes) {
    const cloud_vf dx = cloud_load(X + k) - px, dy = cloud_load(Y + k) - py,
                   dz = cloud_load(Z + k) - pz;
    const cloud_vf q = (dx * dx + dy * dy) + dz * dz;
    std::memcpy(d2 + k, &q, sizeof q);
    const cloud_vi in = q <= r2;
    const cloud_vf wx = cloud_select(dx, in), wy = cloud_select(dy, in), wz = cloud_select(dz, in);
    v[0] += (cloud_vf)(one & in);
    v[1] += wx;
    v[2] += wy;
    v[3] += wz;
    v[4] += wx * wx;
    v[5] += wx * wy;
    v[6] += wx * wz;
    v[7] += wy * wy;
    v[8] += wy * wz;
    v[9] += wz * wz;
  }
  for (int c = 0; c < 10; ++c)
    for (std::size_t l = 0; l < lanes; ++l) a[c][l] = v[c][l];
#else
  for (auto& row : a)
    for (float& x : row) x = 0.0f;
  for (std::size_t k = 0; k < blk.padded; k += lanes)
    for (std::size_t l = 0; l < lanes; ++l) {
      const float dx = X[k + l] - px, dy = Y[k + l] - py, dz = Z[k + l] - pz;
      const float q = squared_distance(dx, dy, dz);
      d2[k + l] = q;
      const bool in = q <= r2;
      const float wx = in ? dx : 0.0f, wy = in ? dy : 0.0f, wz = in ? dz : 0.0f;
      a[0][l] += in ? 1.0f : 0.0f;
      a[1][l] += wx;
      a[2][l] += wy;
      a[3][l] += wz;
      a[4][l] += wx * wx;
      a[5][l] += wx * wy;
      a[6][l] += wx * wz;
      a[7][l] += wy * wy;
      a[8][l] += wy * wz;
      a[9][l] += wz * wz;
    }
#endif
  count = 0.0f;
  for (int c = 0; c < 9; ++c) s[c] = 0.0f;
  for (std::size_t l = 0; l < lanes; ++l) {
    count += a[0][l];
    for (int c = 0; c < 9; ++c) s[c] += a[c + 1][l];
  }
}

}  // namespace detail

/// Normals and curvature of every point of `cloud` (§III-B) using the neighbour index `index`
/// built over the same cloud, and, when `graph` is not null, the radius graph of `graph_radius`
/// (<= params.radius; neighbours sorted by index, the point itself excluded) in the same pass
/// (the region growing's neighbourhoods). Writes into `out`, reusing its memory.
///
/// The neighbourhood N(p) is exactly the points within params.radius (the grid's candidates are
/// tested one by one); the moments are summed in float relative to p, in a fixed order that
/// depends only on the index (vectorized lanes), so the result is deterministic; the 3x3
/// eigenproblem is solved in double.
inline void estimate_normals(const cloud_view& cloud, const grid_index& index,
                             const normal_params& params, normals_result& out,
                             neighbour_graph* graph, float graph_radius, normals_scratch& scratch) {
  params.validate();
  DOORGEOM_CHECK(index.size() <= cloud.size(), "estimate_normals: index must be built over cloud");
  DOORGEOM_CHECK(!graph || (graph_radius >= 0.0f && graph_radius <= params.radius),
                 "estimate_normals: graph_radius must be in [0, radius]");
  const std::size_t n = cloud.size();
  out.normals.assign(n, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  out.curvature.assign(n, std::numeric_limits<float>::infinity());
  out.valid = 0;
  const float min_n = static_cast<float>(std::max<std::size_t>(3, params.min_neighbours));
  const float r2 = params.radius * params.radius;
  const float g2 = graph_radius * graph_radius;
  radius_graph_workspace& gw = scratch.graph;
  if (graph) gw.begin_rows(index.size());
  index.for_each_cell_block(
      params.radius, gw.block, [&](std::uint32_t b, std::uint32_t e, const cell_block& blk) {
        if (gw.d2.size() < blk.padded) gw.d2.resize(std::max(blk.padded, 2 * gw.d2.size()));
        for (std::uint32_t j = b; j < e; ++j) {
          const Eigen::Vector3f p = index.sorted_point(j);
          const std::uint32_t i = index.sorted_index(j);
          float cnt = 0;
          float s[9];
          detail::block_moments(blk, p, r2, gw.d2.data(), cnt, s);
          if (graph) gw.append_row(blk, gw.d2.data(), g2, j);
          if (!(cnt >= min_n)) continue;
          const Eigen::Vector3d s1(s[0], s[1], s[2]);
          Eigen::Matrix3d s2;
          s2 << s[3], s[4], s[5], s[4], s[6], s[7], s[5], s[7], s[8];
          detail::normal_from_moments(s1, s2, static_cast<std::size_t>(cnt), p, params.viewpoint,
                                      out.normals[i], out.curvature[i]);
          if (std::isfinite(out.curvature[i])) ++out.valid;
        }
      });
  if (graph) gw.finish(index, n, *graph);
}

/// Normals and curvature of every point of `cloud` using an index built over it (no graph).
inline void estimate_normals(const cloud_view& cloud, const grid_index& index,
                             const normal_params& params, normals_result& out) {
  normals_scratch scratch;
  estimate_normals(cloud, index, params, out, nullptr, 0.0f, scratch);
}

/// Caller-owned scratch for the self-indexing estimate_normals.
struct normals_workspace {
  grid_index index;
  normals_scratch scratch;
};

/// Normals and curvature of `cloud` (§III-B); builds a grid of cell = radius in `ws`.
inline void estimate_normals(const cloud_view& cloud, const normal_params& params,
                             normals_workspace& ws, normals_result& out) {
  params.validate();
  ws.index.build(cloud, params.radius);
  estimate_normals(cloud, ws.index, params, out, nullptr, 0.0f, ws.scratch);
}

/// Normals and curvature of `cloud`, by value.
[[nodiscard]] inline normals_result estimate_normals(const cloud_view& cloud,
                                                     const normal_params& params = {}) {
  normals_workspace ws;
  normals_result out;
  estimate_normals(cloud, params, ws, out);
  return out;
}

/// Normals of an organized cloud from image neighbourhoods: the neighbours of pixel (u, v) are
/// the valid points of the (2 half_window + 1)^2 window within `params.radius` of it (no index
/// needed). Same conventions as estimate_normals. Throws when the cloud is not organized.
inline void estimate_normals_organized(const cloud_view& cloud, int half_window,
                                       const normal_params& params, normals_result& out) {
  DOORGEOM_CHECK(cloud.is_organized(), "estimate_normals_organized: cloud must be organized");
  DOORGEOM_CHECK(half_window >= 1 && half_window <= 64,
                 "estimate_normals_organized: half_window must be in [1, 64]");
  params.validate();
  const std::size_t n = cloud.size();
  out.normals.assign(n, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  out.curvature.assign(n, std::numeric_limits<float>::infinity());
  out.valid = 0;
  const auto w = static_cast<std::int64_t>(cloud.width()),
             h = static_cast<std::int64_t>(cloud.height());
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
      for (std::int64_t y = std::max<std::int64_t>(0, v - half_window);
           y <= std::min(h - 1, v + half_window); ++y)
        for (std::int64_t x = std::max<std::int64_t>(0, u - half_window);
             x <= std::min(w - 1, u + half_window); ++x) {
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
      detail::normal_from_moments(s1, s2, cnt, p, params.viewpoint, out.normals[i],
                                  out.curvature[i]);
      if (std::isfinite(out.curvature[i])) ++out.valid;
    }
}

/// Normals of an organized cloud from image neighbourhoods, by value.
[[nodiscard]] inline normals_result estimate_normals_organized(const cloud_view& cloud,
                                                               int half_window,
                                                               const normal_params& params = {}) {
  normals_result out;
  estimate_normals_organized(cloud, half_window, params, out);
  return out;
}

}  // namespace doorgeom
