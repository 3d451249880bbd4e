// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// DBSCAN on line segments with a pluggable segment distance (monocular-depth thesis §4.2.4,
/// "Algorithm Modification"; Table 4.1), with an index over eps-expanded bounding boxes that gives
/// exactly the clusters of the O(n^2) brute force.
///
/// ## The two distances of the thesis, defined exactly
///
/// The thesis describes its distances in words only. doorgeom defines them as follows, for
/// segments s = [s.a, s.b] and t = [t.a, t.b]:
///
/// (a) standard (`standard_segment_distance`, the thesis' first distance, "the Euclidean norm of
///     the perpendicular vector extending from one line to the endpoint of another line"): for an
///     endpoint p of one segment and the other segment s, let tau = (p - s.a).(s.b - s.a) /
///     |s.b - s.a|^2 be the parameter of the foot of the perpendicular from p onto s's line, and
///
///         f(p, s) = |(s.b - s.a) x (p - s.a)| / |s.b - s.a|    if 0 <= tau <= 1
///                 = +inf                                      otherwise (no perpendicular)
///         D_perp(s, t) = min( f(t.a, s), f(t.b, s), f(s.a, t), f(s.b, t) )
///
/// (b) modified (`modified_segment_distance`, the thesis' modification): with theta(s, t) the
///     orientation-free angle between the segments (`angle_between`, in [0, 90] degrees),
///
///         D_mod(s, t) = +inf                               if theta(s, t) > max_angle (10 deg)
///                     = min( D_perp(s, t), M(s, t) )       otherwise
///
///     where M is the Manhattan distance between the facing endpoints measured in the line's own
///     axes: u is the unit bisector of the two directions (after flipping one so that they point
///     the same way), n its normal, and
///
///         M(s, t) = min over p in {s.a, s.b}, q in {t.a, t.b} of  |(p - q).u| + |(p - q).n|.
///
/// Why these choices:
/// - The perpendicular is taken only where it *lands on* the other segment. The thesis calls its
///   segments "lines" throughout; a perpendicular vector from a segment to a point exists when
///   the point lies beside the segment. This is also the only reading under which the thesis'
///   stated weakness of the first distance exists -- it fails on "wider discontinuities between
///   segments of the same line that lay on a shared straight trajectory": two consecutive
///   fragments separated by a gap have no endpoint beside the other, so D_perp = inf, while
///   overlapping fragments are at their (small) perpendicular offset. To the unrestricted
///   infinite line, collinear fragments would be at distance 0 whatever their gap and any two
///   collinear segments at opposite image borders would be neighbours: DBSCAN would stop being a
///   local method, and no spatial index could be exact. With the restriction, D_perp(s, t) is the
///   distance from a point of t to a point of s, so at least their Euclidean distance.
/// - The smallest over all four endpoints, both directions: symmetric (DBSCAN needs it: core
///   counts and neighbourhoods must agree both ways, as for scikit-learn's precomputed matrices),
///   and a short fragment lying along a longer segment is near it whichever one is taken as the
///   reference line. It also joins a segment to one it touches at a T or an X junction -- the
///   false merges the angle gate of (b) then removes.
/// - Manhattan "along the line's own axis": the thesis measures it along the image axis of the
///   intended line (x for horizontal, y for vertical lines); in the lines' own frame (u, n) this is
///   the same for axis-aligned lines and stays rotation-invariant for tilted ones. The facing
///   endpoints are the pair with the smallest such distance, so the gap between consecutive
///   fragments is what counts -- the relaxation that joins fragments across a gap, where D_perp
///   is infinite.
/// - The angle gate uses the thesis' 10 degrees, inclusive (theta <= max_angle clusters). It is
///   evaluated as |u x v| <= tan(max_angle) |u . v| on the direction vectors u, v, which is the
///   same condition (no atan2 per pair).
///
/// ## Degenerate segments
/// A zero-length segment has no orientation, so the angle gate cannot be evaluated on it; a
/// segment with a NaN or infinite coordinate has no position. Both are *invalid*: they are
/// nobody's neighbour (not even their own), hence always noise, with either distance. Duplicates
/// are ordinary segments at distance 0 from each other.
///
/// ## The index
/// `segment_index_query` stores each valid segment in the cells of a uniform grid covered by its
/// bounding box expanded by eps (plus a rounding margin); a query visits the cells of the query
/// segment's own box, reports each candidate from exactly one cell (the lowest cell the two boxes
/// share), and keeps those with distance <= eps. Every pluggable distance must be at least the
/// Euclidean distance between the two segments (both distances here are: D_perp and M are each at
/// least the distance between some point of s and some point of t), so no neighbour is missed; the
/// final test is the same `distance(s_min, s_max) <= eps` as in the brute force (always called with
/// the lower index first), so the neighbour sets, and hence the labels, are identical. Segments
/// whose expanded box covers more than 64 cells (rare, very long diagonal ones) are kept in a list
/// that every query scans. The cell side is max(eps, mean expanded box side). The cells are a dense
/// array of per-cell lists (built by counting sort) unless that array would be much larger than
/// the entries (sparse scenes, far outliers); then sorted (cell, segment) keys are searched.
/// `segment_dbscan` asks the index once per segment for its neighbours j >= i only and runs
/// DBSCAN on the resulting `precomputed_neighbours` lists, so every pair's distance is evaluated
/// once (DBSCAN itself would query each neighbourhood in both passes and from both ends).
///
/// The segment distance concept (`Distance`):
/// \code
/// struct my_distance {
///   // Symmetric, >= 0, and >= the Euclidean distance between the two segments (for the index).
///   template <class Scalar>
///   Scalar operator()(const segment<Scalar>& s, const segment<Scalar>& t) const;
///   void validate() const;   // optional: throws doorgeom::invalid_argument on bad parameters
///   auto prepare() const;    // optional: an equivalent functor that is cheaper per pair
/// };
/// \endcode

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "doorgeom/cluster/dbscan.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/core/types.hpp"

namespace doorgeom {

namespace detail {
/// Per-segment quantities shared by the distance terms (one sqrt per segment).
template <class Scalar>
struct segment_frame {
  vec2<Scalar> a, d;  // start and b - a
  Scalar len2, len;
  explicit segment_frame(const segment<Scalar>& s) noexcept
      : a(s.a), d(s.b - s.a), len2(d.squaredNorm()), len(std::sqrt(len2)) {}
  // f(p, s): perpendicular distance when the foot lies on the segment, else +inf.
  Scalar foot(const vec2<Scalar>& p) const noexcept {
    if (!(len2 > Scalar(0))) return constants<Scalar>::infinity();
    const vec2<Scalar> w = p - a;
    const Scalar t = w.dot(d);
    if (!(t >= Scalar(0) && t <= len2)) return constants<Scalar>::infinity();
    return std::abs(cross2(d, w)) / len;
  }
};

template <class Scalar>
inline Scalar perpendicular_distance(const segment<Scalar>& s, const segment_frame<Scalar>& fs,
                                     const segment<Scalar>& t,
                                     const segment_frame<Scalar>& ft) noexcept {
  return std::min(std::min(fs.foot(t.a), fs.foot(t.b)), std::min(ft.foot(s.a), ft.foot(s.b)));
}

template <class Scalar>
inline Scalar manhattan_distance(const segment<Scalar>& s, const segment_frame<Scalar>& fs,
                                 const segment<Scalar>& t,
                                 const segment_frame<Scalar>& ft) noexcept {
  vec2<Scalar> u1 = fs.len > Scalar(0) ? vec2<Scalar>(fs.d / fs.len) : vec2<Scalar>::Zero();
  vec2<Scalar> u2 = ft.len > Scalar(0) ? vec2<Scalar>(ft.d / ft.len) : vec2<Scalar>::Zero();
  if (u1.dot(u2) < Scalar(0)) u2 = -u2;
  vec2<Scalar> u = u1 + u2;
  const Scalar norm = u.norm();
  u = norm > Scalar(0) ? vec2<Scalar>(u / norm) : vec2<Scalar>(vec2<Scalar>::UnitX());
  const vec2<Scalar> ps[2] = {s.a, s.b}, qs[2] = {t.a, t.b};
  Scalar best = constants<Scalar>::infinity();
  for (const auto& p : ps)
    for (const auto& q : qs) {
      const vec2<Scalar> e = p - q;
      // |e.u| + |e.n| with n = (-u.y, u.x)
      best = std::min(best, Scalar(std::abs(e.dot(u)) + std::abs(u.x() * e.y() - u.y() * e.x())));
    }
  return best;
}
}  // namespace detail

/// D_perp(s, t): the thesis' first ("perpendicular") segment distance (§4.2.4) as defined in this
/// file's comment: the smallest perpendicular distance from one segment's line to an endpoint of
/// the other whose perpendicular foot lies on the segment; +inf when no endpoint has one.
/// Symmetric.
template <class Scalar>
inline Scalar perpendicular_segment_distance(const segment<Scalar>& s,
                                             const segment<Scalar>& t) noexcept {
  return detail::perpendicular_distance(s, detail::segment_frame<Scalar>(s), t,
                                        detail::segment_frame<Scalar>(t));
}

/// M(s, t): Manhattan distance between the facing endpoints in the axes (u, n) of the two
/// segments' bisector direction (§4.2.4 modification; file comment). Degenerate segments fall
/// back to the other's direction or the image axes.
template <class Scalar>
inline Scalar axis_manhattan_distance(const segment<Scalar>& s, const segment<Scalar>& t) noexcept {
  return detail::manhattan_distance(s, detail::segment_frame<Scalar>(s), t,
                                    detail::segment_frame<Scalar>(t));
}

/// The thesis' first segment distance D_perp (§4.2.4); see the file comment.
struct standard_segment_distance {
  template <class Scalar>
  Scalar operator()(const segment<Scalar>& s, const segment<Scalar>& t) const noexcept {
    return perpendicular_segment_distance(s, t);
  }
  void validate() const noexcept {}
};

/// D_mod with its angle bound prepared: the gate theta <= max_angle is evaluated as
/// |u x v| <= tan(max_angle) |u . v| (equivalent for max_angle < 90 degrees; always true at 90),
/// which avoids an atan2 per pair. Made by modified_segment_distance::prepare().
struct prepared_modified_segment_distance {
  double tan_max_angle = 0;  ///< tan(max_angle)
  bool all_angles = false;   ///< max_angle >= 90 degrees: no gate
  template <class Scalar>
  Scalar operator()(const segment<Scalar>& s, const segment<Scalar>& t) const noexcept {
    if (is_degenerate(s) || is_degenerate(t)) return constants<Scalar>::infinity();
    if (!all_angles) {  // the gate first: it rejects most candidate pairs, before any sqrt
      const vec2<Scalar> ds = s.b - s.a, dt = t.b - t.a;
      const double c = std::abs(static_cast<double>(cross2(ds, dt)));
      const double d = std::abs(static_cast<double>(ds.dot(dt)));
      if (!(c <= tan_max_angle * d)) return constants<Scalar>::infinity();
    }
    const detail::segment_frame<Scalar> fs(s), ft(t);
    return std::min(detail::perpendicular_distance(s, fs, t, ft),
                    detail::manhattan_distance(s, fs, t, ft));
  }
};

/// The thesis' modified segment distance D_mod (§4.2.4): infinite beyond the angle gate, else
/// min(D_perp, M); see the file comment.
struct modified_segment_distance {
  double max_angle_deg = 10;  ///< degrees: segments cluster only if their angle <= this (§4.2.4)

  void validate() const {
    DOORGEOM_CHECK(max_angle_deg >= 0 && max_angle_deg <= 90, "max_angle_deg must be in [0, 90]");
  }
  /// The same distance with tan(max_angle) computed once (used by the DBSCAN front-ends).
  prepared_modified_segment_distance prepare() const noexcept {
    prepared_modified_segment_distance p;
    p.all_angles = max_angle_deg >= 90;
    p.tan_max_angle = p.all_angles ? 0.0 : std::tan(deg2rad(max_angle_deg));
    return p;
  }
  template <class Scalar>
  Scalar operator()(const segment<Scalar>& s, const segment<Scalar>& t) const noexcept {
    return prepare()(s, t);
  }
};

/// Segment DBSCAN parameters. The thesis gives no values; these are doorgeom's, chosen on its
/// Table 4.1 reproduction (tests/test_segments_table41.cpp, docs/rgbd.md).
struct segment_dbscan_params {
  double eps = 6;           ///< px: neighbourhood radius eps of the segment distance; > 0
  std::size_t min_pts = 2;  ///< MinPts, the segment itself counted (sklearn min_samples); >= 1

  /// Throws doorgeom::invalid_argument naming the first field out of range.
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(eps) && eps > 0,
                   "segment_dbscan_params.eps must be finite and > 0");
    DOORGEOM_CHECK(min_pts >= 1, "segment_dbscan_params.min_pts must be >= 1");
  }
};

/// True when a segment takes part in clustering: finite coordinates and non-zero length.
template <class Scalar>
inline bool is_clusterable(const segment<Scalar>& s) noexcept {
  return all_finite(s.a) && all_finite(s.b) && !is_degenerate(s);
}

namespace detail {
template <class D, class = void>
struct has_validate : std::false_type {};
template <class D>
struct has_validate<D, std::void_t<decltype(std::declval<const D&>().validate())>>
    : std::true_type {};
template <class D>
void validate_distance(const D& d) {
  if constexpr (has_validate<D>::value) d.validate();
}
template <class D, class = void>
struct has_prepare : std::false_type {};
template <class D>
struct has_prepare<D, std::void_t<decltype(std::declval<const D&>().prepare())>> : std::true_type {
};
/// `d.prepare()` when the policy offers it (a cheaper equivalent functor), else `d` itself.
template <class D>
auto prepare_distance(const D& d) {
  if constexpr (has_prepare<D>::value)
    return d.prepare();
  else
    return d;
}
template <class D>
using prepared_distance_t = decltype(prepare_distance(std::declval<const D&>()));
}  // namespace detail

/// Neighbour query over segments with the eps-expanded bounding-box grid described in the file
/// comment. Non-owning: the segments must outlive the query. Not thread-safe to build; queries
/// are const and may run concurrently.
template <class Scalar, class Distance = modified_segment_distance>
class segment_index_query {
 public:
  segment_index_query() = default;

  /// (Re)build the index; reuses memory of a previous build. Throws if eps <= 0.
  void build(const segment<Scalar>* segs, std::size_t n, double eps, const Distance& distance) {
    DOORGEOM_CHECK(eps > 0 && std::isfinite(eps), "eps must be > 0 and finite");
    detail::validate_distance(distance);
    segs_ = segs;
    n_ = n;
    eps_ = eps;
    distance_ = detail::prepare_distance(distance);
    valid_.assign(n, 0);
    box_.resize(n);
    double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x;
    double max_abs = 0, side_sum = 0;
    std::size_t valid_count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& s = segs[i];
      if (!is_clusterable(s)) continue;
      valid_[i] = 1;
      ++valid_count;
      box b;
      b.x0 = std::min<double>(s.a.x(), s.b.x());
      b.x1 = std::max<double>(s.a.x(), s.b.x());
      b.y0 = std::min<double>(s.a.y(), s.b.y());
      b.y1 = std::max<double>(s.a.y(), s.b.y());
      box_[i] = b;
      lo_x = std::min(lo_x, b.x0);
      lo_y = std::min(lo_y, b.y0);
      max_abs = std::max({max_abs, std::abs(b.x0), std::abs(b.x1), std::abs(b.y0), std::abs(b.y1)});
      side_sum += std::max(b.x1 - b.x0, b.y1 - b.y0);
    }
    // Rounding margin: the distance is evaluated in Scalar, so a pair that the brute force keeps
    // at d <= eps may be a few ulps (of the coordinates) closer than its exact distance.
    margin_ = eps + 64 * double(std::numeric_limits<Scalar>::epsilon()) * (max_abs + eps);
    const double mean_side = valid_count ? side_sum / double(valid_count) + 2 * margin_ : 0;
    cell_ = std::max(eps, mean_side);
    inv_cell_ = 1.0 / cell_;
    lo_x_ = lo_x - margin_;
    lo_y_ = lo_y - margin_;
    entries_.clear();
    large_.clear();
    range_.resize(n);
    std::uint32_t max_cx = 0, max_cy = 0;
    std::uint64_t entry_count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!valid_[i]) continue;
      const box& b = box_[i];
      cell_range r;
      r.x0 = cell_x(b.x0 - margin_);
      r.x1 = cell_x(b.x1 + margin_);
      r.y0 = cell_y(b.y0 - margin_);
      r.y1 = cell_y(b.y1 + margin_);
      range_[i] = r;
      if (is_large(r)) {
        large_.push_back(i);
        continue;
      }
      entry_count += cells_of(r);
      max_cx = std::max(max_cx, r.x1);
      max_cy = std::max(max_cy, r.y1);
    }
    // Dense grid (counting sort into per-cell lists, O(n)) when it is not much larger than the
    // entries; otherwise sorted (cell, segment) keys, so that memory stays O(entries).
    width_ = std::uint64_t(max_cx) + 1;
    const std::uint64_t cells = width_ * (std::uint64_t(max_cy) + 1);
    dense_ = cells <= 4 * entry_count + 4096;
    items_.resize(entry_count);
    if (dense_) {
      cell_start_.assign(cells + 1, 0);
      for (std::size_t i = 0; i < n; ++i)
        if (valid_[i] && !is_large(range_[i]))
          for_cells(range_[i], [&](std::uint64_t c) { ++cell_start_[c + 1]; });
      for (std::uint64_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
      fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
      for (std::size_t i = 0; i < n; ++i)
        if (valid_[i] && !is_large(range_[i]))
          for_cells(range_[i], [&](std::uint64_t c) { items_[fill_[c]++] = i; });
      keys_.clear();
    } else {
      for (std::size_t i = 0; i < n; ++i)
        if (valid_[i] && !is_large(range_[i]))
          for (std::uint32_t y = range_[i].y0; y <= range_[i].y1; ++y)
            for (std::uint32_t x = range_[i].x0; x <= range_[i].x1; ++x)
              entries_.push_back({pack(x, y), i});
      std::sort(entries_.begin(), entries_.end(), [](const entry& a, const entry& b) {
        return a.k < b.k || (a.k == b.k && a.i < b.i);
      });
      keys_.resize(entries_.size());
      for (std::size_t e = 0; e < entries_.size(); ++e) {
        keys_[e] = entries_[e].k;
        items_[e] = entries_[e].i;
      }
    }
  }

  std::size_t size() const noexcept { return n_; }

  template <class Visit>
  void for_each_neighbour(std::size_t i, Visit&& visit) const {
    for_each_neighbour_from(i, 0, visit);
  }

  /// As for_each_neighbour, but only neighbours j >= first; candidates below `first` are
  /// skipped before their distance is evaluated (precomputed_neighbours::build uses first = i, so
  /// that each pair's distance is computed once).
  template <class Visit>
  void for_each_neighbour_from(std::size_t i, std::size_t first, Visit&& visit) const {
    if (!valid_[i]) return;
    const box& bi = box_[i];
    const cell_range& ri = range_[i];
    if (is_large(ri)) {
      // A large query scans everything (there are few of these).
      for (std::size_t j = first; j < n_; ++j)
        if (valid_[j] && boxes_near(bi, box_[j]) && near(i, j) && !visit(j)) return;
      return;
    }
    // Cells of the query's own (unexpanded) box; j is reported only from the lowest cell shared
    // by i's box and j's expanded box.
    const std::uint32_t qx0 = cell_x(bi.x0), qx1 = cell_x(bi.x1);
    const std::uint32_t qy0 = cell_y(bi.y0), qy1 = cell_y(bi.y1);
    auto consider = [&](std::uint32_t x, std::uint32_t y, std::size_t j) {
      if (j < first) return true;
      const cell_range& rj = range_[j];
      if (x != std::max(qx0, rj.x0) || y != std::max(qy0, rj.y0)) return true;
      return !(boxes_near(bi, box_[j]) && near(i, j)) || visit(j);
    };
    if (dense_) {
      const std::uint64_t height = cell_start_.size() > 1 ? (cell_start_.size() - 1) / width_ : 0;
      for (std::uint32_t y = qy0; y <= qy1 && y < height; ++y)
        for (std::uint32_t x = qx0; x <= qx1 && x < width_; ++x) {
          const std::uint64_t c = std::uint64_t(y) * width_ + x;
          for (std::size_t e = cell_start_[c]; e < cell_start_[c + 1]; ++e)
            if (!consider(x, y, items_[e])) return;
        }
    } else {
      for (std::uint32_t y = qy0; y <= qy1; ++y) {
        auto it = std::lower_bound(keys_.begin(), keys_.end(), pack(qx0, y));
        const std::uint64_t last = pack(qx1, y);
        for (; it != keys_.end() && *it <= last; ++it) {
          const auto e = static_cast<std::size_t>(it - keys_.begin());
          if (!consider(static_cast<std::uint32_t>(*it & 0xFFFFFFFFu), y, items_[e])) return;
        }
      }
    }
    for (const std::size_t j : large_)
      if (j >= first && boxes_near(bi, box_[j]) && near(i, j) && !visit(j)) return;
  }

  /// Index statistics (for tests and benchmarks).
  std::size_t entry_count() const noexcept { return items_.size(); }
  bool dense() const noexcept { return dense_; }
  std::size_t large_count() const noexcept { return large_.size(); }

 private:
  static constexpr std::uint64_t large_cells = 64;
  struct box {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  struct cell_range {
    std::uint32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  struct entry {
    std::uint64_t k;
    std::size_t i;
  };
  static std::uint64_t cells_of(const cell_range& r) noexcept {
    return std::uint64_t(r.x1 - r.x0 + 1) * std::uint64_t(r.y1 - r.y0 + 1);
  }
  static bool is_large(const cell_range& r) noexcept { return cells_of(r) > large_cells; }
  template <class F>
  void for_cells(const cell_range& r, F&& f) const {
    for (std::uint32_t y = r.y0; y <= r.y1; ++y)
      for (std::uint32_t x = r.x0; x <= r.x1; ++x) f(std::uint64_t(y) * width_ + x);
  }
  static std::uint64_t pack(std::uint32_t x, std::uint32_t y) noexcept {
    return (std::uint64_t(y) << 32) | std::uint64_t(x);
  }
  // Monotone coordinate -> cell maps, clamped to 2^31 cells (monotone, so still exact).
  std::uint32_t to_cell(double v, double lo) const noexcept {
    const double c = std::floor((v - lo) * inv_cell_);
    return static_cast<std::uint32_t>(std::clamp(c, 0.0, 2147483647.0));
  }
  std::uint32_t cell_x(double v) const noexcept { return to_cell(v, lo_x_); }
  std::uint32_t cell_y(double v) const noexcept { return to_cell(v, lo_y_); }
  bool boxes_near(const box& a, const box& b) const noexcept {
    return a.x0 <= b.x1 + margin_ && b.x0 <= a.x1 + margin_ && a.y0 <= b.y1 + margin_ &&
           b.y0 <= a.y1 + margin_;
  }
  bool near(std::size_t i, std::size_t j) const {
    const auto& s = segs_[std::min(i, j)];
    const auto& t = segs_[std::max(i, j)];
    return static_cast<double>(distance_(s, t)) <= eps_;
  }

  const segment<Scalar>* segs_ = nullptr;
  std::size_t n_ = 0;
  double eps_ = 0, margin_ = 0, cell_ = 1, inv_cell_ = 1, lo_x_ = 0, lo_y_ = 0;
  detail::prepared_distance_t<Distance> distance_{};
  std::vector<std::uint8_t> valid_;
  std::vector<box> box_;
  std::vector<cell_range> range_;
  std::vector<entry> entries_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::size_t> items_;
  std::vector<std::size_t> large_;
  std::vector<std::size_t> cell_start_, fill_;
  std::uint64_t width_ = 1;
  bool dense_ = true;
};

/// Workspace for segment DBSCAN: the index, the neighbour graph and the expansion stack.
template <class Scalar, class Distance = modified_segment_distance>
struct segment_dbscan_workspace {
  segment_index_query<Scalar, Distance> index;
  precomputed_neighbours graph;
  dbscan_workspace dbscan;
};

/// DBSCAN on segments with distance `distance` (default: the thesis' modified distance), using
/// the exact bounding-box index (§4.2.4). Labels: cluster ids or dbscan_noise per segment, border
/// ties as in cluster/dbscan.hpp; invalid (zero-length, non-finite) segments are noise. Empty
/// input gives no clusters. Throws if eps <= 0, min_pts < 1 or the distance's parameters are bad.
template <class Scalar, class Distance>
void segment_dbscan(const std::vector<segment<Scalar>>& segments,
                    const segment_dbscan_params& params, const Distance& distance,
                    segment_dbscan_workspace<Scalar, Distance>& ws, dbscan_result& out) {
  params.validate();
  ws.index.build(segments.data(), segments.size(), params.eps, distance);
  // Each pair's distance once: the index reports i itself and its neighbours j > i, the graph
  // stores both directions.
  ws.graph.build(segments.size(), [&](std::size_t i, auto&& visit) {
    ws.index.for_each_neighbour_from(i, i, visit);
  });
  dbscan(ws.graph, params.min_pts, ws.dbscan, out);
}

/// DBSCAN on segments, by value; see above.
template <class Scalar, class Distance = modified_segment_distance>
[[nodiscard]] dbscan_result segment_dbscan(const std::vector<segment<Scalar>>& segments,
                                           const segment_dbscan_params& params = {},
                                           const Distance& distance = {}) {
  dbscan_result out;
  segment_dbscan_workspace<Scalar, Distance> ws;
  segment_dbscan(segments, params, distance, ws, out);
  return out;
}

/// The O(n^2) reference of segment_dbscan: same neighbour predicate, no index.
template <class Scalar, class Distance = modified_segment_distance>
[[nodiscard]] dbscan_result segment_dbscan_brute_force(const std::vector<segment<Scalar>>& segments,
                                                       const segment_dbscan_params& params = {},
                                                       const Distance& distance = {}) {
  params.validate();
  detail::validate_distance(distance);
  const auto prepared = detail::prepare_distance(distance);
  auto q = make_brute_force_query(
      segments.size(), params.eps,
      [&](std::size_t i, std::size_t j) { return prepared(segments[i], segments[j]); },
      [&](std::size_t i) { return is_clusterable(segments[i]); });
  return dbscan(q, params.min_pts);
}

}  // namespace doorgeom
