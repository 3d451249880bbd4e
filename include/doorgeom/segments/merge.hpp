// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Merging of collinear segments whose facing endpoints are close
/// (lsd-door-detection-indoor-vehicle §3.3: LSD cuts one physical line into pieces where the
/// gradient orientation changes; the pieces are merged before the door search).
///
/// Exact definition (the paper gives none; this one is symmetric, order-independent and testable):
/// two segments s, t are *mergeable* when, with L the longer and S the shorter of the two (both
/// roles tried when their lengths are equal),
///   1. angle_between(s, t) <= max_angle,
///   2. both endpoints of S lie within max_line_distance of L's line, and
///   3. the gap between their projections onto L's direction is <= max_gap (overlap is fine).
/// Mergeability is closed transitively: each connected component of the "mergeable" graph over the
/// selected input segments becomes one output segment, the total least squares line of the
/// members' endpoints (each weighted by its segment's length) spanning all of their projections.
/// Segments that the selection predicate rejects pass through unchanged. Degenerate segments
/// (zero length, NaN) never merge and pass through unchanged.
///
/// Output order: one entry per component, in the order of the smallest input index in it; a
/// merged segment is oriented so that its larger direction component is positive (vertical
/// segments run top to bottom, horizontal ones left to right). The paper merges only the vertical
/// segments, for speed: pass `is_near_vertical` as the predicate for that.
///
/// The search sorts the selected segments by their bounding boxes (expanded by max_gap +
/// max_line_distance, a conservative bound on the distance of mergeable segments) and sweeps in x;
/// the result equals the brute-force O(n^2) pairing exactly (tested).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

#include <Eigen/Eigenvalues>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/segment.hpp"

namespace doorgeom {

/// Parameters of merge_collinear. The paper names no values; these suit 640x480 LSD output.
struct merge_params {
  double max_angle_deg = 3.0;      ///< angle between the segments, degrees
  double max_line_distance = 2.0;  ///< offset of the shorter's endpoints from the longer's line, px
  double max_gap = 12.0;           ///< gap between facing endpoints along the line, px

  /// Throws doorgeom::invalid_argument naming the first field out of range (NaN included).
  void validate() const {
    DOORGEOM_CHECK(max_angle_deg >= 0 && max_angle_deg <= 90,
                   "merge_params.max_angle_deg must be in [0, 90]");
    DOORGEOM_CHECK(std::isfinite(max_line_distance) && max_line_distance >= 0,
                   "merge_params.max_line_distance must be finite and >= 0");
    DOORGEOM_CHECK(std::isfinite(max_gap) && max_gap >= 0,
                   "merge_params.max_gap must be finite and >= 0");
  }
};

/// Predicate: the segment is within `tolerance_deg` of the vertical image axis (paper assumption
/// 1, "nearly perpendicular to the horizontal axis"). Degenerate segments are not vertical.
struct is_near_vertical {
  double tolerance_deg = 10.0;
  template <class Scalar>
  bool operator()(const segment<Scalar>& s) const noexcept {
    return static_cast<double>(angle_to_vertical(s)) <=
           tolerance_deg * constants<double>::deg_to_rad();
  }
};

/// Predicate selecting every segment.
struct select_all {
  template <class Scalar>
  bool operator()(const segment<Scalar>&) const noexcept {
    return true;
  }
};

/// Reusable buffers: after the first call, calls with no more segments do not allocate.
struct merge_workspace {
  std::vector<std::size_t> selected, order, parent, first_index, group_of;
  std::vector<double> box;  // 4 per selected segment: xmin, xmax, ymin, ymax (expanded)
};

namespace detail {

inline std::size_t uf_find(std::vector<std::size_t>& parent, std::size_t i) noexcept {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}
inline void uf_union(std::vector<std::size_t>& parent, std::size_t a, std::size_t b) noexcept {
  a = uf_find(parent, a);
  b = uf_find(parent, b);
  if (a == b) return;
  if (b < a) std::swap(a, b);
  parent[b] = a;  // the smaller index is the root: deterministic
}

template <class Scalar>
inline bool mergeable_one_way(const segment<Scalar>& longer, const segment<Scalar>& shorter,
                              double max_line_distance, double max_gap) noexcept {
  if (!(static_cast<double>(distance_to_line(shorter.a, longer)) <= max_line_distance) ||
      !(static_cast<double>(distance_to_line(shorter.b, longer)) <= max_line_distance))
    return false;
  const vec2<Scalar> d = direction(longer);
  return -static_cast<double>(overlap_along(longer, shorter, d)) <= max_gap;
}

}  // namespace detail

/// True when s and t are mergeable (see the file comment).
template <class Scalar>
inline bool mergeable(const segment<Scalar>& s, const segment<Scalar>& t,
                      const merge_params& p) noexcept {
  if (is_degenerate(s) || is_degenerate(t)) return false;
  const double ang = static_cast<double>(angle_between(s, t));
  if (!(ang <= p.max_angle_deg * constants<double>::deg_to_rad())) return false;
  const Scalar ls = squared_length(s), lt = squared_length(t);
  if (ls > lt) return detail::mergeable_one_way(s, t, p.max_line_distance, p.max_gap);
  if (lt > ls) return detail::mergeable_one_way(t, s, p.max_line_distance, p.max_gap);
  return detail::mergeable_one_way(s, t, p.max_line_distance, p.max_gap) &&
         detail::mergeable_one_way(t, s, p.max_line_distance, p.max_gap);
}

/// The single segment replacing a group (file comment): length-weighted TLS line of the
/// endpoints, spanning every member's projection. `members` index into `segs`.
template <class Scalar>
inline segment<Scalar> fuse_segments(const std::vector<segment<Scalar>>& segs,
                                     const std::size_t* members, std::size_t count) {
  if (count == 1) return segs[members[0]];
  // Centre at the first endpoint for precision, accumulate in double.
  const Eigen::Vector2d o = segs[members[0]].a.template cast<double>();
  double wsum = 0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < count; ++k) {
    const auto& s = segs[members[k]];
    const double w = static_cast<double>(length(s));
    c += w * ((s.a.template cast<double>() - o) + (s.b.template cast<double>() - o));
    wsum += 2 * w;
  }
  c /= wsum;
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < count; ++k) {
    const auto& s = segs[members[k]];
    const double w = static_cast<double>(length(s));
    const Eigen::Vector2d p = s.a.template cast<double>() - o - c,
                          q = s.b.template cast<double>() - o - c;
    C += w * (p * p.transpose() + q * q.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es;
  es.computeDirect(C);
  Eigen::Vector2d d = es.eigenvectors().col(1);
  if (std::abs(d.y()) > std::abs(d.x()) ? d.y() < 0 : d.x() < 0) d = -d;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < count; ++k) {
    const auto& s = segs[members[k]];
    for (const auto& e : {s.a, s.b}) {
      const double t = (e.template cast<double>() - o - c).dot(d);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
  }
  const Eigen::Vector2d a = o + c + lo * d, b = o + c + hi * d;
  return segment<Scalar>(a.template cast<Scalar>(), b.template cast<Scalar>());
}

namespace detail {
template <class Scalar>
inline void emit_groups(const std::vector<segment<Scalar>>& segs, merge_workspace& ws,
                        std::vector<segment<Scalar>>& out) {
  // Members of every group in ascending index order; groups ordered by their smallest index.
  const std::size_t n = segs.size();
  auto& group_of = ws.group_of;
  group_of.assign(n, n);  // n = pass-through
  for (std::size_t k = 0; k < ws.selected.size(); ++k)
    group_of[ws.selected[k]] = ws.selected[uf_find(ws.parent, k)];
  // Counting sort of members by group root (roots are input indices).
  auto& order = ws.order;
  auto& start = ws.first_index;
  start.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++start[(group_of[i] == n ? i : group_of[i]) + 1];
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  order.resize(n);
  {
    std::vector<std::size_t>& cursor = ws.selected;  // `selected` is no longer needed: reuse it
    cursor.assign(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[cursor[group_of[i] == n ? i : group_of[i]]++] = i;
  }
  out.clear();
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t b = start[r], e = start[r + 1];
    if (b == e) continue;
    if (e - b == 1 || group_of[order[b]] == n)
      out.push_back(segs[order[b]]);
    else
      out.push_back(fuse_segments(segs, order.data() + b, e - b));
  }
}
}  // namespace detail

/// Merge the selected collinear segments (file comment) into `out`, reusing `ws`.
template <class Scalar, class Select = select_all>
inline void merge_collinear(const std::vector<segment<Scalar>>& segs, const merge_params& p,
                            merge_workspace& ws, std::vector<segment<Scalar>>& out,
                            Select select = Select()) {
  p.validate();
  const std::size_t n = segs.size();
  ws.selected.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (!is_degenerate(segs[i]) && select(segs[i])) ws.selected.push_back(i);
  const std::size_t m = ws.selected.size();
  ws.parent.resize(m);
  std::iota(ws.parent.begin(), ws.parent.end(), std::size_t(0));
  const double grow = p.max_gap + p.max_line_distance;
  ws.box.resize(4 * m);
  for (std::size_t k = 0; k < m; ++k) {
    const auto& s = segs[ws.selected[k]];
    const double ax = static_cast<double>(s.a.x()), bx = static_cast<double>(s.b.x());
    const double ay = static_cast<double>(s.a.y()), by = static_cast<double>(s.b.y());
    ws.box[4 * k + 0] = std::min(ax, bx) - grow;
    ws.box[4 * k + 1] = std::max(ax, bx) + grow;
    ws.box[4 * k + 2] = std::min(ay, by) - grow;
    ws.box[4 * k + 3] = std::max(ay, by) + grow;
  }
  ws.order.resize(m);
  std::iota(ws.order.begin(), ws.order.end(), std::size_t(0));
  std::sort(ws.order.begin(), ws.order.end(), [&](std::size_t i, std::size_t j) {
    return ws.box[4 * i] < ws.box[4 * j] || (ws.box[4 * i] == ws.box[4 * j] && i < j);
  });
  for (std::size_t u = 0; u < m; ++u) {
    const std::size_t i = ws.order[u];
    for (std::size_t v = u + 1; v < m; ++v) {
      const std::size_t j = ws.order[v];
      if (ws.box[4 * j] > ws.box[4 * i + 1]) break;
      if (ws.box[4 * j + 2] > ws.box[4 * i + 3] || ws.box[4 * i + 2] > ws.box[4 * j + 3]) continue;
      if (mergeable(segs[ws.selected[i]], segs[ws.selected[j]], p))
        detail::uf_union(ws.parent, i, j);
    }
  }
  detail::emit_groups(segs, ws, out);
}

/// Convenience overload returning the merged segments.
template <class Scalar, class Select = select_all>
[[nodiscard]] inline std::vector<segment<Scalar>> merge_collinear(
    const std::vector<segment<Scalar>>& segs, const merge_params& p = {},
    Select select = Select()) {
  merge_workspace ws;
  std::vector<segment<Scalar>> out;
  merge_collinear(segs, p, ws, out, select);
  return out;
}

/// Brute-force reference: every pair tested, same grouping rule and output. O(n^2); for tests.
template <class Scalar, class Select = select_all>
[[nodiscard]] inline std::vector<segment<Scalar>> merge_collinear_brute_force(
    const std::vector<segment<Scalar>>& segs, const merge_params& p = {},
    Select select = Select()) {
  p.validate();
  merge_workspace ws;
  for (std::size_t i = 0; i < segs.size(); ++i)
    if (!is_degenerate(segs[i]) && select(segs[i])) ws.selected.push_back(i);
  const std::size_t m = ws.selected.size();
  ws.parent.resize(m);
  std::iota(ws.parent.begin(), ws.parent.end(), std::size_t(0));
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      if (mergeable(segs[ws.selected[i]], segs[ws.selected[j]], p))
        detail::uf_union(ws.parent, i, j);
  std::vector<segment<Scalar>> out;
  detail::emit_groups(segs, ws, out);
  return out;
}

/// doorgeom's chaining of collinear fragments (an extension of §3.3 for the door search): a
/// door edge broken by a hinge, a lock or a shadow, or bent by lens distortion, comes out of LSD as
/// several pieces whose *facing* endpoints are close and offset little, though the far ends may
/// lie several pixels off the other piece's line (so `mergeable`, which tests both endpoints of
/// the shorter piece against the longer's line, refuses them). A fragment t *continues* u when,
/// with d the unit direction of u and t oriented along d,
///   1. angle_between(u, t) <= max_angle,
///   2. the gap g = (t.a - u.b) . d lies in [-max_overlap, G] and t ends beyond u
///      ((t.b - u.b) . d > 0), where G = max(max_gap, gap_per_length * min(|u|, |t|)): two long
///      fragments may bridge a longer gap (a hinge or a lock hides more of a long door edge than
///      LSD cuts from a short texture line); gap_per_length = 0 (default) keeps G = max_gap,
///   3. the junction is tight: t.a lies within max_offset of u's line and u.b within max_offset
///      of t's line.
/// Each fragment takes as its successor the continuing fragment whose start is nearest to its end
/// (ties: the lower index). Every maximal chain of two or more fragments, from a fragment that is
/// no other's successor, is emitted as one segment: the length-weighted total least squares line of
/// its members spanning their projections (`fuse_segments`). The input pieces are not consumed:
/// the caller keeps them and adds the chains. Fragments shorter than min_length or degenerate do
/// not take part. O(n^2) in the number of taking part fragments.
/// The input's orientation does not matter: each fragment is first oriented along its dominant
/// axis (downwards when |dy| >= |dx|, else rightwards), so that the pieces of one line agree; only
/// pieces of a line within max_angle of 45 degrees can fall on both sides of that rule, and two
/// pieces that then point at each other form no chain (no loop, no error).
struct chain_params {
  double max_angle_deg = 3.0;   ///< angle between consecutive fragments, degrees
  double max_gap = 40.0;        ///< gap between facing endpoints along the line, px
  double max_overlap = 4.0;     ///< facing endpoints may overlap by this much, px
  double max_offset = 3.0;      ///< lateral offset at the junction, px
  double min_length = 0.0;      ///< fragments shorter than this do not take part, px
  double gap_per_length = 0.0;  ///< the gap may also reach this * the shorter fragment's length
                                ///< (0 = off: max_gap only)

  /// Throws doorgeom::invalid_argument naming the first field out of range (NaN included).
  void validate() const {
    const auto ok = [](double v) { return std::isfinite(v) && v >= 0; };
    DOORGEOM_CHECK(max_angle_deg >= 0 && max_angle_deg <= 90,
                   "chain_params.max_angle_deg must be in [0, 90]");
    DOORGEOM_CHECK(ok(max_gap), "chain_params.max_gap must be finite and >= 0");
    DOORGEOM_CHECK(ok(max_overlap), "chain_params.max_overlap must be finite and >= 0");
    DOORGEOM_CHECK(ok(max_offset), "chain_params.max_offset must be finite and >= 0");
    DOORGEOM_CHECK(ok(min_length), "chain_params.min_length must be finite and >= 0");
    DOORGEOM_CHECK(ok(gap_per_length), "chain_params.gap_per_length must be finite and >= 0");
  }
};

/// Reusable buffers of chain_collinear.
struct chain_workspace {
  std::vector<std::size_t> next, members;
  std::vector<unsigned char> has_pred;
};

/// The chains of collinear fragments of `segs` (see chain_params) into `out` (cleared first), in
/// the order of their first fragment's index.
template <class Scalar>
inline void chain_collinear(const std::vector<segment<Scalar>>& segs, const chain_params& p,
                            chain_workspace& ws, std::vector<segment<Scalar>>& out) {
  p.validate();
  out.clear();
  const std::size_t n = segs.size();
  ws.next.assign(n, n);
  ws.has_pred.assign(n, 0);
  const double max_angle = p.max_angle_deg * constants<double>::deg_to_rad();
  auto usable = [&](const segment<Scalar>& s) {
    return !is_degenerate(s) && static_cast<double>(length(s)) >= p.min_length;
  };
  // Along the dominant axis: downwards when |dy| >= |dx|, else rightwards (see above).
  auto oriented = [&](std::size_t k) {
    segment<Scalar> s = segs[k];
    const vec2<Scalar> v = s.b - s.a;
    if (std::abs(v.y()) >= std::abs(v.x()) ? v.y() < 0 : v.x() < 0) std::swap(s.a, s.b);
    return s;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!usable(segs[i])) continue;
    const segment<Scalar> u = oriented(i);
    const vec2<Scalar> d = direction(u);
    const double len_u = static_cast<double>(length(u));
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || !usable(segs[j])) continue;
      segment<Scalar> t = segs[j];
      if (d.dot(t.b - t.a) < 0) std::swap(t.a, t.b);
      if (!(static_cast<double>(angle_between(u, t)) <= max_angle)) continue;
      const double g = static_cast<double>(d.dot(t.a - u.b));
      const double max_gap =
          std::max(p.max_gap, p.gap_per_length * std::min(len_u, static_cast<double>(length(t))));
      if (g < -p.max_overlap || g > max_gap || !(static_cast<double>(d.dot(t.b - u.b)) > 0))
        continue;
      if (!(static_cast<double>(distance_to_line(t.a, u)) <= p.max_offset) ||
          !(static_cast<double>(distance_to_line(u.b, t)) <= p.max_offset))
        continue;
      const double e = static_cast<double>((t.a - u.b).norm());
      if (e < best) best = e, ws.next[i] = j;
    }
    if (ws.next[i] != n) ws.has_pred[ws.next[i]] = 1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (ws.has_pred[i] || ws.next[i] == n) continue;
    ws.members.clear();
    // The successor relation strictly advances the far end along each step's direction; the
    // count guard makes termination unconditional.
    for (std::size_t k = i; k != n && ws.members.size() <= n; k = ws.next[k])
      ws.members.push_back(k);
    out.push_back(fuse_segments(segs, ws.members.data(), ws.members.size()));
  }
}

}  // namespace doorgeom
