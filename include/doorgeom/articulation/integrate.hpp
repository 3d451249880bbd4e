// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Door/drawer hypotheses by hierarchical integration of MPHs (teaching-doors-drawers-ddd §IV-B,
/// Algorithm 1). A hypothesis is H = (eta, ^C T_A, s, r, o, Theta).
///
/// Doors (Algorithm 1):
/// 1. z-axis candidates from every pair of MPHs whose x-axes differ by at least
///    `min_pair_angle_deg` (z_axis_candidate), clustered on the sphere, sign-invariant
///    (greedy_clusters, angle <= `z_cluster_angle_deg`); each cluster C^z gives z and Pi.
/// 2. Top and bottom faces: d_i^t, d_i^b = z.c_i +- (the half extent of h_i's front rectangle
///    along z), clustered (1-D, `face_cluster_m`) over chi(C^z) as Algorithm 1 lines 6-9 do.
/// 3. MPPIs of the pairs of chi(C^z), clustered in 3-D (`mppi_cluster_m`); for each cluster C^a:
///    p and r_x by the closed-form minimum of E(p, r_x) (fit_joint_axis).
///    An MPH on the other side of the axis than the majority shows the panel's inner face (its
///    x-axis, turned to the camera, is -x_B): its x-axis is turned and the axis fitted again.
/// 4. Outer faces: d_i^o, the largest distance of a corner of h_i's front rectangle from the
///    axis along the panel's in-plane horizontal direction z x x~_i on the panel's side of the
///    axis, clustered (1-D); the inner face is at distance 0 (§IV-B).
/// 5. One door hypothesis per (d^o, d^b, d^t): s = (s_x, d^o, d^t - d^b), r = (r_x, sigma d^o / 2)
///    (sigma = the side of the axis the panel lies on), S_A on the axis at mid-height
///    (d^t + d^b) / 2 above Pi, x_A = x~ of the MPH of the earliest frame in chi(C^a) (rule
///    chosen: a demonstration starts with the part closed, so the earliest MPH is the zero
///    state; the paper does not say how it fixes x_A), Theta = the angles from x_A to every x~_i
///    about z with their frames, o = the sign of their sum (+1 when 0).
/// Drawers ("a similar but simpler procedure", not described in the paper; doorgeom's rule):
/// 1. The MPH normals x_B,i are clustered on the sphere (sign-aware: normals face the camera,
///    angle <= `drawer_axis_angle_deg`); each cluster's mean is the pull direction x.
/// 2. e_i = x.c_i; a cluster whose e_i span less than `min_drawer_travel_m` is not a drawer.
/// 3. z = the mean of the MPH rectangles' z-axes (each turned towards the camera's up, -y) made
///    perpendicular to x, y = z x x; the front's edges
///    in y and z are the medians over the cluster of each MPH rectangle's edges; MPHs with an
///    edge farther than `drawer_front_tolerance_m` from them are dropped (a closed front merged
///    with the carcass, a parallel wall).
/// 4. S_A = S_B at the zero state: the most retracted front e_0 = min e_i (a drawer is only
///    pulled out of its closed position), r = 0, o = 1, Theta = (e_i - e_0, k_i).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "doorgeom/articulation/joint_axis.hpp"
#include "doorgeom/articulation/model.hpp"
#include "doorgeom/articulation/moving_part.hpp"
#include "doorgeom/core/check.hpp"

namespace doorgeom {

/// A pair (theta, k) of the state sequence Theta.
struct state_sample {
  double state = 0;       ///< theta (rad) or extension (m)
  std::size_t frame = 0;  ///< k
};

/// A door/drawer hypothesis H = (eta, ^C T_A, s, r, o, Theta) (§IV-B).
struct part_hypothesis {
  part_model model;
  std::vector<state_sample> states;  ///< Theta, by frame
};

/// Parameters of integrate_hypotheses (§IV-B; the paper gives no values).
struct integrate_params {
  double min_pair_angle_deg = 10.0;        ///< pairs of MPHs closer in angle give no z candidate
  double z_cluster_angle_deg = 5.0;        ///< z-axis clustering threshold
  std::size_t min_z_cluster = 3;           ///< fewest z candidates of a z-axis hypothesis
  double mppi_cluster_m = 0.05;            ///< MPPI clustering threshold, m
  std::size_t min_mppi_cluster = 3;        ///< fewest MPPIs of a joint-axis hypothesis
  double face_cluster_m = 0.03;            ///< face-distance clustering threshold, m
  std::size_t min_face_cluster = 2;        ///< fewest face distances of a cluster
  std::size_t max_face_clusters = 3;       ///< largest face clusters kept per face (bounded work)
  double drawer_axis_angle_deg = 8.0;      ///< drawer normal clustering threshold
  std::size_t min_drawer_cluster = 3;      ///< fewest MPHs of a drawer hypothesis
  double min_drawer_travel_m = 0.03;       ///< least spread of the front positions, m
  double drawer_front_tolerance_m = 0.05;  ///< an MPH's front edges vs the median front, m
  bool doors = true;                       ///< generate door hypotheses
  bool drawers = true;                     ///< generate drawer hypotheses

  void validate() const {
    auto angle = [](double a) { return std::isfinite(a) && a > 0 && a < 90; };
    DOORGEOM_CHECK(angle(min_pair_angle_deg),
                   "integrate_params.min_pair_angle_deg must be in (0, 90)");
    DOORGEOM_CHECK(angle(z_cluster_angle_deg),
                   "integrate_params.z_cluster_angle_deg must be in (0, 90)");
    DOORGEOM_CHECK(angle(drawer_axis_angle_deg),
                   "integrate_params.drawer_axis_angle_deg must be in (0, 90)");
    DOORGEOM_CHECK(std::isfinite(mppi_cluster_m) && mppi_cluster_m > 0,
                   "integrate_params.mppi_cluster_m must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(face_cluster_m) && face_cluster_m > 0,
                   "integrate_params.face_cluster_m must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(drawer_front_tolerance_m) && drawer_front_tolerance_m > 0,
                   "integrate_params.drawer_front_tolerance_m must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(min_drawer_travel_m) && min_drawer_travel_m >= 0,
                   "integrate_params.min_drawer_travel_m must be finite and >= 0");
    DOORGEOM_CHECK(min_z_cluster >= 1, "integrate_params.min_z_cluster must be >= 1");
    DOORGEOM_CHECK(min_mppi_cluster >= 1, "integrate_params.min_mppi_cluster must be >= 1");
    DOORGEOM_CHECK(min_face_cluster >= 1, "integrate_params.min_face_cluster must be >= 1");
    DOORGEOM_CHECK(max_face_clusters >= 1 && max_face_clusters <= 16,
                   "integrate_params.max_face_clusters must be in [1, 16]");
    DOORGEOM_CHECK(min_drawer_cluster >= 2, "integrate_params.min_drawer_cluster must be >= 2");
  }
};

/// The hypotheses of integrate_hypotheses.
struct integrate_result {
  std::vector<part_hypothesis> hypotheses;
  std::size_t z_clusters = 0, axis_clusters = 0;  ///< counts of C^z and C^a
  void clear() {
    hypotheses.clear();
    z_clusters = axis_clusters = 0;
  }
};

namespace detail {

/// The four corners of an MPH's front rectangle (camera frame).
inline std::array<Eigen::Vector3d, 4> mph_corners(const moving_part_hypothesis& h) {
  const Eigen::Isometry3d& T = h.T_camera_panel;
  const double hx = 0.5 * h.size.x(), hy = 0.5 * h.size.y(), hz = 0.5 * h.size.z();
  return {T * Eigen::Vector3d(hx, -hy, -hz), T * Eigen::Vector3d(hx, hy, -hz),
          T * Eigen::Vector3d(hx, hy, hz), T * Eigen::Vector3d(hx, -hy, hz)};
}

inline Eigen::Vector3d flat(const Eigen::Vector3d& v, const Eigen::Vector3d& z) {
  return v - v.dot(z) * z;
}

/// The clusters of `v` (largest first, at most `keep`) as centres.
inline void face_centres(const std::vector<double>& v, const integrate_params& p,
                         std::vector<double>& out) {
  std::vector<int> labels;
  std::vector<std::size_t> counts;
  const std::size_t min_size = std::min(p.min_face_cluster, v.size());
  const int k = greedy_clusters(
      v.size(),
      [&](std::size_t i, std::size_t j) { return std::abs(v[i] - v[j]) <= p.face_cluster_m; },
      min_size, labels, counts);
  cluster_means(v, labels, k, p.max_face_clusters, out);
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// Algorithm 1 lines 12-20 for one MPPI cluster: door hypotheses into `out`.
inline void doors_for_axis(const std::vector<moving_part_hypothesis>& mphs,
                           const std::vector<std::size_t>& members, const Eigen::Vector3d& z,
                           const std::vector<double>& tops, const std::vector<double>& bottoms,
                           const integrate_params& p, std::vector<part_hypothesis>& out) {
  std::vector<Eigen::Vector3d> cs, xs;
  for (std::size_t i : members) {
    cs.push_back(mphs[i].T_camera_panel.translation());
    xs.push_back(mphs[i].T_camera_panel.linear().col(0));
  }
  joint_axis_fit axis = fit_joint_axis(cs, xs, z);
  if (!axis.found) return;
  // An MPH's x-axis faces the camera, but x_B is fixed to the panel: a panel turned beyond the
  // line of sight shows its inner face and its MPH's x-axis is -x_B. The panel lies on one side
  // of the axis in every state, so MPHs on the other side of the majority are turned and the
  // axis fitted again.
  {
    std::vector<double> sd;
    for (std::size_t m = 0; m < members.size(); ++m)
      sd.push_back(z.cross(flat(xs[m], z).normalized()).dot(flat(cs[m], z) - axis.p));
    const double major = median(sd) < 0 ? -1.0 : 1.0;
    bool turned = false;
    for (std::size_t m = 0; m < members.size(); ++m)
      if (sd[m] * major < 0) {
        xs[m] = -xs[m];
        turned = true;
      }
    if (turned) {
      axis = fit_joint_axis(cs, xs, z);
      if (!axis.found) return;
    }
  }
  // zero state: the earliest MPH
  std::size_t first = members[0];
  for (std::size_t i : members)
    if (mphs[i].frame < mphs[first].frame) first = i;
  std::size_t first_m = 0;
  for (std::size_t m = 0; m < members.size(); ++m)
    if (members[m] == first) first_m = m;
  const Eigen::Vector3d xA = flat(xs[first_m], z).normalized();
  // the side of the axis the panel lies on
  std::vector<double> side;
  for (std::size_t m = 0; m < members.size(); ++m) {
    const Eigen::Vector3d xt = flat(xs[m], z).normalized();
    side.push_back(z.cross(xt).dot(flat(cs[m], z) - axis.p));
  }
  const double sigma = median(side) < 0 ? -1.0 : 1.0;
  std::vector<double> outer;
  std::vector<state_sample> theta;
  double sum = 0;
  for (std::size_t m = 0; m < members.size(); ++m) {
    const moving_part_hypothesis& h = mphs[members[m]];
    const Eigen::Vector3d xt = flat(xs[m], z).normalized(), w = z.cross(xt);
    double d = -1e300;
    for (const auto& q : mph_corners(h)) d = std::max(d, sigma * w.dot(flat(q, z) - axis.p));
    outer.push_back(d);
    const double th = std::atan2(xA.cross(xt).dot(z), xA.dot(xt));
    theta.push_back({th, h.frame});
    sum += th;
  }
  std::sort(theta.begin(), theta.end(),
            [](const state_sample& a, const state_sample& b) { return a.frame < b.frame; });
  std::vector<double> outers;
  face_centres(outer, p, outers);
  Eigen::Matrix3d R;
  R.col(0) = xA;
  R.col(1) = z.cross(xA);
  R.col(2) = z;
  for (double d_o : outers)
    for (double d_b : bottoms)
      for (double d_t : tops) {
        if (!(d_o > 0.02) || !(d_t - d_b > 0.02)) continue;
        part_hypothesis H;
        H.model.type = part_type::door;
        H.model.T_camera_joint.linear() = R;
        H.model.T_camera_joint.translation() = axis.p + 0.5 * (d_t + d_b) * z;
        H.model.size = Eigen::Vector3d(mphs[first].size.x(), d_o, d_t - d_b);
        H.model.r = Eigen::Vector2d(axis.r_x, sigma * 0.5 * d_o);
        H.model.o = sum < 0 ? -1 : 1;
        H.states = theta;
        out.push_back(std::move(H));
      }
}

/// Algorithm 1: door hypotheses of all MPHs.
inline void door_hypotheses(const std::vector<moving_part_hypothesis>& mphs,
                            const integrate_params& p, integrate_result& out) {
  const std::size_t n = mphs.size();
  const double deg = M_PI / 180.0;
  struct cand {
    Eigen::Vector3d z;
    std::size_t i, j;
  };
  std::vector<cand> cands;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      Eigen::Vector3d z;
      if (z_axis_candidate(mphs[i].T_camera_panel.linear().col(0),
                           mphs[j].T_camera_panel.linear().col(0), p.min_pair_angle_deg * deg, z))
        cands.push_back({z, i, j});
    }
  std::vector<int> zl;
  std::vector<std::size_t> counts;
  const double cz = std::cos(p.z_cluster_angle_deg * deg);
  std::vector<Eigen::Vector3d> zs;
  for (const auto& c : cands) zs.push_back(c.z);
  const int kz = greedy_clusters(
      cands.size(), [&](std::size_t a, std::size_t b) { return std::abs(zs[a].dot(zs[b])) >= cz; },
      p.min_z_cluster, zl, counts);
  out.z_clusters += static_cast<std::size_t>(kz);
  for (int c = 0; c < kz; ++c) {
    Eigen::Vector3d z = cluster_direction(zs, zl, c);
    if (z.y() > 0) z = -z;
    // chi(C^z)
    std::vector<char> in(n, 0);
    for (std::size_t a = 0; a < cands.size(); ++a)
      if (zl[a] == c) in[cands[a].i] = in[cands[a].j] = 1;
    std::vector<std::size_t> chi;
    for (std::size_t i = 0; i < n; ++i)
      if (in[i]) chi.push_back(i);
    // top and bottom faces (lines 6-9)
    std::vector<double> dt, db;
    for (std::size_t i : chi) {
      const Eigen::Isometry3d& T = mphs[i].T_camera_panel;
      const double h = 0.5 * (std::abs(z.dot(T.linear().col(1))) * mphs[i].size.y() +
                              std::abs(z.dot(T.linear().col(2))) * mphs[i].size.z());
      dt.push_back(z.dot(T.translation()) + h);
      db.push_back(z.dot(T.translation()) - h);
    }
    std::vector<double> tops, bottoms;
    face_centres(dt, p, tops);
    face_centres(db, p, bottoms);
    // MPPIs (line 10) and their clusters (line 11)
    struct mp {
      Eigen::Vector3d q;
      std::size_t i, j;
    };
    std::vector<mp> mppis;
    for (std::size_t a = 0; a < chi.size(); ++a)
      for (std::size_t b = a + 1; b < chi.size(); ++b) {
        const auto& A = mphs[chi[a]].T_camera_panel;
        const auto& B = mphs[chi[b]].T_camera_panel;
        if (A.linear().col(0).cross(B.linear().col(0)).norm() <
            std::sin(p.min_pair_angle_deg * deg))
          continue;
        Eigen::Vector3d q;
        if (mppi(A.translation(), A.linear().col(0), B.translation(), B.linear().col(0), z, q))
          mppis.push_back({q, chi[a], chi[b]});
      }
    std::vector<int> al;
    const double r2 = p.mppi_cluster_m * p.mppi_cluster_m;
    const int ka = greedy_clusters(
        mppis.size(),
        [&](std::size_t a, std::size_t b) { return (mppis[a].q - mppis[b].q).squaredNorm() <= r2; },
        p.min_mppi_cluster, al, counts);
    out.axis_clusters += static_cast<std::size_t>(ka);
    for (int ca = 0; ca < ka; ++ca) {
      std::vector<char> ina(n, 0);
      for (std::size_t a = 0; a < mppis.size(); ++a)
        if (al[a] == ca) ina[mppis[a].i] = ina[mppis[a].j] = 1;
      std::vector<std::size_t> members;
      for (std::size_t i = 0; i < n; ++i)
        if (ina[i]) members.push_back(i);
      if (members.size() < 3) continue;
      doors_for_axis(mphs, members, z, tops, bottoms, p, out.hypotheses);
    }
  }
}

/// The drawer procedure (see the file comment).
inline void drawer_hypotheses(const std::vector<moving_part_hypothesis>& mphs,
                              const integrate_params& p, integrate_result& out) {
  const std::size_t n = mphs.size();
  std::vector<Eigen::Vector3d> xs;
  for (const auto& h : mphs) xs.push_back(h.T_camera_panel.linear().col(0));
  const double cx = std::cos(p.drawer_axis_angle_deg * M_PI / 180.0);
  std::vector<int> labels;
  std::vector<std::size_t> counts;
  const int k = greedy_clusters(
      n, [&](std::size_t a, std::size_t b) { return xs[a].dot(xs[b]) >= cx; }, p.min_drawer_cluster,
      labels, counts);
  for (int c = 0; c < k; ++c) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < n; ++i)
      if (labels[i] == c) {
        x += xs[i];
        members.push_back(i);
      }
    x.normalize();
    // z: the mean of the members' rectangle z-axes (aligned with the camera's up, -y), made
    // perpendicular to x
    Eigen::Vector3d zm = Eigen::Vector3d::Zero();
    for (std::size_t i : members) {
      const Eigen::Vector3d zi = mphs[i].T_camera_panel.linear().col(2);
      zm += zi.y() > 0 ? Eigen::Vector3d(-zi) : zi;
    }
    Eigen::Vector3d z = zm - zm.dot(x) * x;
    if (z.norm() < 1e-6) z = x.unitOrthogonal();
    z.normalize();
    const Eigen::Vector3d y = z.cross(x);
    std::size_t first = members[0];
    double lo = 1e300, hi = -1e300;
    std::vector<double> ylo, yhi, zlo, zhi;
    for (std::size_t i : members) {
      const double e = x.dot(mphs[i].T_camera_panel.translation());
      lo = std::min(lo, e);
      hi = std::max(hi, e);
      if (mphs[i].frame < mphs[first].frame) first = i;
      double a = 1e300, b = -1e300, cc = 1e300, d = -1e300;
      for (const auto& q : mph_corners(mphs[i])) {
        a = std::min(a, y.dot(q));
        b = std::max(b, y.dot(q));
        cc = std::min(cc, z.dot(q));
        d = std::max(d, z.dot(q));
      }
      ylo.push_back(a);
      yhi.push_back(b);
      zlo.push_back(cc);
      zhi.push_back(d);
    }
    const double y0 = median(ylo), y1 = median(yhi), z0 = median(zlo), z1 = median(zhi);
    if (!(y1 - y0 > 0.02) || !(z1 - z0 > 0.02)) continue;
    // the members whose front agrees with the median front (a front merged with its
    // surroundings, or another parallel surface, does not)
    std::vector<std::size_t> kept;
    for (std::size_t m = 0; m < members.size(); ++m)
      if (std::abs(ylo[m] - y0) <= p.drawer_front_tolerance_m &&
          std::abs(yhi[m] - y1) <= p.drawer_front_tolerance_m &&
          std::abs(zlo[m] - z0) <= p.drawer_front_tolerance_m &&
          std::abs(zhi[m] - z1) <= p.drawer_front_tolerance_m)
        kept.push_back(members[m]);
    if (kept.size() < p.min_drawer_cluster) continue;
    members = kept;
    lo = 1e300;
    hi = -1e300;
    for (std::size_t i : members) {
      const double e = x.dot(mphs[i].T_camera_panel.translation());
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
    if (hi - lo < p.min_drawer_travel_m) continue;
    const double e0 = lo;
    part_hypothesis H;
    H.model.type = part_type::drawer;
    Eigen::Matrix3d R;
    R.col(0) = x;
    R.col(1) = y;
    R.col(2) = z;
    H.model.T_camera_joint.linear() = R;
    H.model.T_camera_joint.translation() = e0 * x + 0.5 * (y0 + y1) * y + 0.5 * (z0 + z1) * z;
    H.model.size = Eigen::Vector3d(mphs[first].size.x(), y1 - y0, z1 - z0);
    H.model.r.setZero();
    H.model.o = 1;
    for (std::size_t i : members)
      H.states.push_back({x.dot(mphs[i].T_camera_panel.translation()) - e0, mphs[i].frame});
    std::sort(H.states.begin(), H.states.end(),
              [](const state_sample& a, const state_sample& b) { return a.frame < b.frame; });
    out.hypotheses.push_back(std::move(H));
  }
}

}  // namespace detail

/// §IV-B: door hypotheses (Algorithm 1) and drawer hypotheses of a set of MPHs (see the file
/// comment). Fewer than 3 MPHs give none.
inline void integrate_hypotheses(const std::vector<moving_part_hypothesis>& mphs,
                                 const integrate_params& p, integrate_result& out) {
  p.validate();
  out.clear();
  if (mphs.size() < 3) return;
  if (p.doors) detail::door_hypotheses(mphs, p, out);
  if (p.drawers) detail::drawer_hypotheses(mphs, p, out);
}

/// Convenience overload of integrate_hypotheses.
[[nodiscard]] inline integrate_result integrate_hypotheses(
    const std::vector<moving_part_hypothesis>& mphs, const integrate_params& p = {}) {
  integrate_result out;
  integrate_hypotheses(mphs, p, out);
  return out;
}

}  // namespace doorgeom
