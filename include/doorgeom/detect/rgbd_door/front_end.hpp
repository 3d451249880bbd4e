// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Front end of the RGB + depth open-door detector (monocular-depth-door-detection-thesis §4.2):
///   §4.2.2 gradient images: Canny on the grey image and on the normalised depth image;
///   §4.2.3 LSD on both gradient images;
///   §4.2.4 the pre-clustering angle filter (vertical / horizontal / outlier) and the modified
///          segment DBSCAN, run on the vertical and the horizontal segments separately;
///   §4.2.5 one RANSAC line prototype per cluster and the length filter -> colour and depth lines.
///
/// Choices where the thesis is loose (each pinned by tests/test_detect_rgbd_front_end.cpp):
/// - Depth normalisation (§4.2.2 "normalisation of depth data is performed to fit the applied
///   Canny filter"): valid depths (finite and > 0; 16-bit: != 0) are min-max mapped to [0, 1];
///   missing depth stays NaN. The same normalised image feeds the edge tests of §4.3.1, so a depth
///   threshold is a share of the image's depth range and metric, relative, scaled or offset depth
///   give the same lines. A constant depth image normalises to 0 everywhere (no edges).
/// - Grey image: ITU-R BT.601 luminance, rounded.
/// - LSD runs on the 0/255 Canny maps, as the thesis does; a one-pixel edge gives LSD two
///   parallel segments (one per side of the thin line) that DBSCAN joins.
/// - MinPts is 1 by default, so a single long segment is still a line; RANSAC points are spaced
///   `point_spacing_px` apart along each segment (the thesis: a number proportional to length).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "doorgeom/cluster/labels.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/random.hpp"
#include "doorgeom/detect/rgbd_door/params.hpp"
#include "doorgeom/detect/rgbd_door/types.hpp"
#include "doorgeom/image/canny.hpp"
#include "doorgeom/image/gaussian.hpp"
#include "doorgeom/image/lsd.hpp"
#include "doorgeom/segments/angle_filter.hpp"
#include "doorgeom/segments/dbscan.hpp"
#include "doorgeom/segments/ransac_line.hpp"

namespace doorgeom {

/// Reusable buffers of the front end (one per thread).
struct rgbd_frontend_workspace {
  image<std::uint8_t> gray;  ///< BT.601 luminance of the colour image
  image<float> depth;        ///< normalised depth in [0, 1], NaN = missing (§4.2.2)
  image<float> depth_raw;    ///< the normalised depth before the optional smoothing
  gaussian_workspace gaussian;
  image<std::uint8_t> colour_edges;  ///< colour gradient image (Canny, §4.2.2)
  image<std::uint8_t> depth_edges;   ///< depth gradient image (Canny on the normalised depth)
  canny_workspace canny;
  lsd_workspace lsd;
  std::vector<lsd_segment> segments;  ///< LSD's output on one gradient image
  std::vector<segment2f> group;       ///< the segments of one angle group
  dbscan_result labels;
  segment_dbscan_workspace<float, modified_segment_distance> dbscan;
  line_prototype_workspace<float> prototypes;
  std::vector<std::size_t> bucket_start, bucket_fill, bucket_members;
};

namespace detail {
template <class T>
inline bool depth_valid(T v) noexcept {
  if constexpr (std::is_same<T, float>::value)
    return std::isfinite(v) && v > 0.0f;
  else
    return v != 0;
}
}  // namespace detail

/// §4.2.2: the depth normalised to [0, 1] over its valid values (see the file comment); `out` is
/// resized to the input. float (any unit) or uint16_t (millimetres) depth.
template <class T>
inline void normalise_depth(image_view<const T> depth, image<float>& out) {
  static_assert(std::is_same<T, float>::value || std::is_same<T, std::uint16_t>::value,
                "doorgeom: normalise_depth supports float and uint16_t depth");
  const int w = depth.width(), h = depth.height();
  out.resize(w, h);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const T v = depth(x, y);
      if (!detail::depth_valid(v)) continue;
      lo = std::min(lo, double(v));
      hi = std::max(hi, double(v));
    }
  const double scale = hi > lo ? 1.0 / (hi - lo) : 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const T v = depth(x, y);
      out(x, y) = detail::depth_valid(v) ? float((double(v) - lo) * scale)
                                         : std::numeric_limits<float>::quiet_NaN();
    }
}

/// The normalised depth (§4.2.2) into ws.depth, low-passed when p.depth_smoothing.ksize > 1.
template <class T>
inline void smoothed_depth(image_view<const T> depth, const rgbd_frontend_params& p,
                           rgbd_frontend_workspace& ws) {
  if (p.depth_smoothing.ksize <= 1) {
    normalise_depth<T>(depth, ws.depth);
    return;
  }
  normalise_depth<T>(depth, ws.depth_raw);
  ws.depth.resize(depth.width(), depth.height());
  gaussian_blur<float>(ws.depth_raw.view(), ws.depth.view(), p.depth_smoothing, ws.gaussian);
}

/// ITU-R BT.601 luminance of an interleaved 8-bit colour view (3 or 4 channels; 1 = grey copy).
inline void luminance(interleaved_view<const std::uint8_t> rgb, image<std::uint8_t>& out) {
  DOORGEOM_CHECK(rgb.channels() == 1 || rgb.channels() == 3 || rgb.channels() == 4,
                 "detect_rgbd_doors: the colour image must have 1, 3 or 4 channels");
  out.resize(rgb.width(), rgb.height());
  for (int y = 0; y < rgb.height(); ++y)
    for (int x = 0; x < rgb.width(); ++x) {
      if (rgb.channels() == 1) {
        out(x, y) = rgb.pixel(x, y)[0];
        continue;
      }
      const double v = 0.299 * rgb.red(x, y) + 0.587 * rgb.green(x, y) + 0.114 * rgb.blue(x, y);
      out(x, y) = static_cast<std::uint8_t>(std::min(255.0, std::round(v)));
    }
}

/// §4.2.2: the two gradient images (Canny maps of ws.gray and of ws.depth).
inline void gradient_images(const rgbd_frontend_params& p, rgbd_frontend_workspace& ws) {
  ws.colour_edges.resize(ws.gray.width(), ws.gray.height());
  ws.depth_edges.resize(ws.depth.width(), ws.depth.height());
  canny(ws.gray.view(), ws.colour_edges.view(), p.colour_canny, ws.canny);
  canny_depth<float>(ws.depth.view(), ws.depth_edges.view(), p.depth_canny, ws.canny);
}

namespace detail {

/// Lines run top to bottom (vertical) or left to right (horizontal).
inline segment2f orient_line(const segment2f& s, bool vertical) noexcept {
  const bool flip = vertical ? s.a.y() > s.b.y() : s.a.x() > s.b.x();
  return flip ? segment2f(s.b, s.a) : s;
}

/// §4.2.4-4.2.5 for one angle group (ws.group): DBSCAN, then one prototype per cluster, kept when
/// at least min_length_px (scaled) long.
inline void cluster_and_prototype(const rgbd_frontend_params& p, double px_scale, bool vertical,
                                  rgbd_frontend_workspace& ws, std::vector<segment2f>& out) {
  segment_dbscan_params dp;
  dp.eps = p.dbscan_eps_px * px_scale;
  dp.min_pts = p.dbscan_min_pts;
  modified_segment_distance dist;
  dist.max_angle_deg = p.dbscan_max_angle_deg;
  segment_dbscan(ws.group, dp, dist, ws.dbscan, ws.labels);
  line_prototype_params lp;
  lp.point_spacing = p.point_spacing_px * px_scale;
  lp.min_length = p.min_length_px * px_scale;
  lp.ransac.inlier_threshold = p.ransac_threshold_px * px_scale;
  lp.ransac.max_iterations = p.ransac_max_iterations;
  lp.ransac.seed = derive_seed(p.seed, vertical ? 1u : 2u);
  // The members of each cluster (cluster/labels.hpp), then one fit per cluster.
  group_by_label(ws.labels.labels, ws.bucket_start, ws.bucket_members, ws.bucket_fill);
  const std::size_t k = ws.bucket_start.size() - 1;
  for (std::size_t c = 0; c < k; ++c) {
    ws.prototypes.cluster.assign(
        ws.bucket_members.begin() + static_cast<std::ptrdiff_t>(ws.bucket_start[c]),
        ws.bucket_members.begin() + static_cast<std::ptrdiff_t>(ws.bucket_start[c + 1]));
    auto proto = fit_line_prototype(ws.group, ws.prototypes.cluster, lp, ws.prototypes,
                                    static_cast<std::uint64_t>(c));
    if (proto) out.push_back(orient_line(proto->seg, vertical));
  }
}

}  // namespace detail

/// §4.2.3-4.2.5 on one gradient image: LSD, the angle filter, DBSCAN per group, prototypes and
/// the length filter. `out` is cleared first.
inline void extract_lines(image_view<const std::uint8_t> edges, const rgbd_frontend_params& p,
                          double px_scale, rgbd_frontend_workspace& ws, rgbd_lines& out) {
  out.clear();
  detect_line_segments<std::uint8_t>(edges, p.lsd, ws.lsd, ws.segments);
  const std::vector<lsd_segment>& segs = ws.segments;
  for (const bool vertical : {true, false}) {
    ws.group.clear();
    const segment_orientation want =
        vertical ? segment_orientation::vertical : segment_orientation::horizontal;
    for (const lsd_segment& s : segs)
      if (classify_orientation(s.segment, p.angles) == want) ws.group.push_back(s.segment);
    detail::cluster_and_prototype(p, px_scale, vertical, ws,
                                  vertical ? out.vertical : out.horizontal);
  }
}

/// The whole §4.2 front end: grey image and normalised depth, the two gradient images, colour
/// lines and depth lines. Sizes must agree (checked by the caller, detect_rgbd_doors).
template <class T>
inline void rgbd_front_end(interleaved_view<const std::uint8_t> rgb, image_view<const T> depth,
                           const rgbd_frontend_params& p, double px_scale,
                           rgbd_frontend_workspace& ws, rgbd_lines& colour, rgbd_lines& depth_out) {
  luminance(rgb, ws.gray);
  smoothed_depth<T>(depth, p, ws);
  gradient_images(p, ws);
  extract_lines(ws.colour_edges.view(), p, px_scale, ws, colour);
  extract_lines(ws.depth_edges.view(), p, px_scale, ws, depth_out);
}

}  // namespace doorgeom
