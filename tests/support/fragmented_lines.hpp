// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Synthetic test data for the thesis' Table 4.1 experiment (monocular-depth thesis §4.2.4,
// Appendix A, Figures A.1-A.5): ground-truth lines in a 600 x 400 image, each broken into noisy
// fragments the way LSD breaks an edge, the fragment's line index as its ground-truth label.
// Shared by tests/test_segments_table41.cpp, the benchmarks and tests/peers/peer_dump.cpp;
// also the RANSAC prototype cluster of tests/test_segments_ransac_line.cpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <doorgeom/core/random.hpp>
#include <doorgeom/core/segment.hpp>

namespace doorgeom_test {

struct fragment_scene_params {
  int lines = 20;                    // ground-truth lines (the thesis: 20 per test)
  double width = 600, height = 400;  // image size, px (the thesis' images, §5.1)
  double min_line_length = 80, max_line_length = 320;  // px
  double min_fragment = 12, max_fragment = 60;         // px, fragment length
  double overlap_probability = 0.7;    // consecutive fragments overlap (LSD's staggered pieces)...
  double max_overlap = 10;             // px: ... by U(1, max_overlap)
  double max_gap = 15;                 // px: otherwise a gap U(1, max_gap) separates them
  double endpoint_sigma = 0.6;         // px, Gaussian noise of every endpoint coordinate
  double axis_aligned_fraction = 0.7;  // share of lines within 10 deg of horizontal or vertical
  double min_separation = 12;  // px between ground-truth lines (rejection sampling; 0 = off)
};

// Euclidean distance between two segments (0 when they cross).
inline double segment_gap(const doorgeom::segment2d& s, const doorgeom::segment2d& t) {
  const auto cr = [](const doorgeom::vec2<double>& o, const doorgeom::vec2<double>& a,
                     const doorgeom::vec2<double>& b) {
    return doorgeom::cross2<double>(a - o, b - o);
  };
  const double d1 = cr(s.a, s.b, t.a), d2 = cr(s.a, s.b, t.b), d3 = cr(t.a, t.b, s.a),
               d4 = cr(t.a, t.b, s.b);
  if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0;
  return std::min(
      std::min(doorgeom::distance_to_segment(t.a, s), doorgeom::distance_to_segment(t.b, s)),
      std::min(doorgeom::distance_to_segment(s.a, t), doorgeom::distance_to_segment(s.b, t)));
}

struct fragment_scene {
  std::vector<doorgeom::segment2d> lines;     // ground truth
  std::vector<doorgeom::segment2d> segments;  // fragments, shuffled
  std::vector<int> truth;                     // line index of each fragment
};

inline fragment_scene make_fragment_scene(std::uint64_t seed, const fragment_scene_params& p = {}) {
  using doorgeom::vec2;
  doorgeom::random_engine rng(seed);
  fragment_scene sc;
  const double pi = 3.14159265358979323846;
  int attempts = 0;
  for (int k = 0; k < p.lines; ++k) {
    double ang;
    if (rng.uniform01() < p.axis_aligned_fraction) {
      const double base = rng.uniform01() < 0.5 ? 0.0 : pi / 2;
      ang = base + rng.uniform(-10.0, 10.0) * pi / 180;
    } else {
      ang = rng.uniform(0.0, pi);
    }
    const vec2<double> d(std::cos(ang), std::sin(ang));
    double len = rng.uniform(p.min_line_length, p.max_line_length);
    // Fit inside the image: shrink until a start point exists.
    const double ex = std::abs(d.x()) * len, ey = std::abs(d.y()) * len;
    const double sx = std::min(ex, p.width - 1), sy = std::min(ey, p.height - 1);
    len = std::min(ex > 0 ? sx / std::abs(d.x()) : len, ey > 0 ? sy / std::abs(d.y()) : len);
    const vec2<double> lo(d.x() < 0 ? -d.x() * len : 0.0, d.y() < 0 ? -d.y() * len : 0.0);
    const vec2<double> span(p.width - std::abs(d.x()) * len, p.height - std::abs(d.y()) * len);
    const vec2<double> a =
        lo + vec2<double>(rng.uniform(0.0, span.x()), rng.uniform(0.0, span.y()));
    const doorgeom::segment2d candidate(a, a + len * d);
    bool clear = true;
    for (const auto& l : sc.lines) clear = clear && segment_gap(l, candidate) >= p.min_separation;
    if (!clear && ++attempts < 20000) {
      --k;
      continue;
    }
    sc.lines.push_back(candidate);
    double t = 0;
    while (t < len) {
      const double f = std::min(rng.uniform(p.min_fragment, p.max_fragment), len - t);
      if (f >= 2) {
        vec2<double> u = a + t * d, v = a + (t + f) * d;
        u += vec2<double>(rng.normal(0.0, p.endpoint_sigma), rng.normal(0.0, p.endpoint_sigma));
        v += vec2<double>(rng.normal(0.0, p.endpoint_sigma), rng.normal(0.0, p.endpoint_sigma));
        sc.segments.emplace_back(u, v);
        sc.truth.push_back(k);
      }
      const double step = rng.uniform01() < p.overlap_probability ? -rng.uniform(1.0, p.max_overlap)
                                                                  : rng.uniform(1.0, p.max_gap);
      t += std::max(1.0, f + step);
    }
  }
  // Shuffle so that labels do not follow input order.
  std::vector<std::size_t> perm(sc.segments.size());
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
  rng.shuffle(perm.begin(), perm.end());
  fragment_scene out;
  out.lines = sc.lines;
  for (const std::size_t i : perm) {
    out.segments.push_back(sc.segments[i]);
    out.truth.push_back(sc.truth[i]);
  }
  return out;
}

// n random segments in a square of side `extent` (lengths 2..max_len, any orientation): the
// brute-force-vs-index and scaling inputs. Density stays constant when extent grows with sqrt(n).
inline std::vector<doorgeom::segment2d> random_segments(std::size_t n, std::uint64_t seed,
                                                        double extent, double max_len) {
  doorgeom::random_engine rng(seed);
  std::vector<doorgeom::segment2d> s;
  s.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const doorgeom::vec2<double> a(rng.uniform(0.0, extent), rng.uniform(0.0, extent));
    const double ang = rng.uniform(0.0, 3.14159265358979323846);
    const double len = rng.uniform(2.0, max_len);
    s.emplace_back(a, a + len * doorgeom::vec2<double>(std::cos(ang), std::sin(ang)));
  }
  return s;
}

// Fragment scenes tiled to about n segments (for the scaling benchmark at constant density).
inline std::vector<doorgeom::segment2d> tiled_fragment_scenes(std::size_t n, std::uint64_t seed) {
  std::vector<doorgeom::segment2d> out;
  std::uint64_t tile = 0;
  while (out.size() < n) {
    const auto sc = make_fragment_scene(seed + tile);
    const double ox = 620.0 * double(tile % 16), oy = 420.0 * double(tile / 16);
    for (const auto& s : sc.segments) {
      if (out.size() >= n) break;
      out.emplace_back(s.a + doorgeom::vec2<double>(ox, oy), s.b + doorgeom::vec2<double>(ox, oy));
    }
    ++tile;
  }
  return out;
}

// Gaussian blobs (sigma 0.8) plus 25% uniform clutter; the box side and the number of blobs grow
// with sqrt(n) and n so that the density stays that of 4000 points in 20^D with 8 blobs.
template <int D>
std::vector<Eigen::Matrix<double, D, 1>> blob_points(std::size_t n, std::uint64_t seed) {
  doorgeom::random_engine rng(seed);
  const double side = 20.0 * std::pow(double(n) / 4000.0, 1.0 / D);
  const std::size_t blobs = std::max<std::size_t>(1, (8 * n + 3999) / 4000);
  std::vector<Eigen::Matrix<double, D, 1>> centres(blobs), pts;
  for (auto& c : centres)
    for (int d = 0; d < D; ++d) c[d] = rng.uniform(0.0, side);
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Matrix<double, D, 1> p;
    if (rng.uniform01() < 0.25) {
      for (int d = 0; d < D; ++d) p[d] = rng.uniform(0.0, side);
    } else {
      const auto& c = centres[rng.uniform_index(centres.size())];
      for (int d = 0; d < D; ++d) p[d] = c[d] + rng.normal(0.0, 0.8);
    }
    pts.push_back(p);
  }
  return pts;
}

// One segment-DBSCAN cluster for the RANSAC line prototypes (thesis §4.2.5): a line from
// (100, 200) of length 300 px at `deg`, broken into 12 noisy fragments, plus 3 stray fragments
// that DBSCAN let in. Shared by tests/test_segments_ransac_line.cpp and its benchmark.
inline std::vector<doorgeom::segment2d> ransac_cluster_at(double deg, std::uint64_t seed) {
  using doorgeom::vec2;
  doorgeom::random_engine rng(seed);
  const double r = deg * 3.14159265358979323846 / 180;
  const vec2<double> o(100, 200), d(std::cos(r), std::sin(r)), n(-d.y(), d.x());
  std::vector<doorgeom::segment2d> out;
  for (int k = 0; k < 12; ++k) {
    const double t0 = 25.0 * k + rng.uniform(0.0, 3.0), t1 = 25.0 * k + 22 + rng.uniform(0.0, 3.0);
    out.emplace_back(o + t0 * d + rng.normal(0.0, 0.4) * n, o + t1 * d + rng.normal(0.0, 0.4) * n);
  }
  for (int k = 0; k < 3; ++k) {
    const vec2<double> p = o + rng.uniform(0.0, 300.0) * d + rng.uniform(5.0, 15.0) * n;
    out.emplace_back(p, p + 10.0 * vec2<double>(std::cos(r + 0.3), std::sin(r + 0.3)));
  }
  return out;
}

}  // namespace doorgeom_test
