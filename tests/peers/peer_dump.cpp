// SPDX-License-Identifier: BSD-3-Clause
// Writes doorgeom results on seeded random inputs to stdout, for the Python peer checks in this
// folder (Shapely, scikit-learn). Usage:
//   doorgeom_peer_dump iou N SEED
//   doorgeom_peer_dump dbscan_points D N SEED EPS MIN_PTS      (D = 2 or 3)
//       one line per point: D coordinates, label, core flag
//   doorgeom_peer_dump dbscan_segments KIND N SEED EPS MIN_PTS DISTANCE
//       KIND = random | scenes, DISTANCE = standard | modified;
//       one line per segment: x1 y1 x2 y2, label, core flag
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <doorgeom/doorgeom.hpp>

#include "../support/fragmented_lines.hpp"

namespace {
constexpr double two_pi = 2 * 3.141592653589793;

// A random convex quadrilateral: four points on an ellipse (centre cx, cy; radii rx, ry; rotation
// rot) at sorted random angles, which are always in convex position; corners counter-clockwise.
doorgeom::quad<double> convex_quad_on_ellipse(doorgeom::random_engine& rng, double cx, double cy,
                                              double rx, double ry, double rot) {
  double ang[4];
  for (double& a : ang) a = rng.uniform(0.0, two_pi);
  std::sort(ang, ang + 4);
  doorgeom::quad<double> q;
  for (int i = 0; i < 4; ++i) {
    const double x = rx * std::cos(ang[i]), y = ry * std::sin(ang[i]);
    q[static_cast<std::size_t>(i)] = {cx + x * std::cos(rot) - y * std::sin(rot),
                                      cy + x * std::sin(rot) + y * std::cos(rot)};
  }
  return q;
}

// A seeded pair of random convex quads that mostly overlap, as detections and ground truth do:
// the first has a random centre in [-1, 1]^2, radii in [0.05, 1] and rotation; the second is
// centred within half the first's smaller radius (per axis) of its centre, with radii 0.5 to 1.5
// times the first's and its own rotation. With seed 20261214, 8210 of 10 000 pairs overlap
// (independent placement overlapped in only ~23%); thin crossing quads still occur.
void random_quad_pair(doorgeom::random_engine& rng, doorgeom::quad<double>& a,
                      doorgeom::quad<double>& b) {
  const double cx = rng.uniform(-1.0, 1.0), cy = rng.uniform(-1.0, 1.0);
  const double rx = rng.uniform(0.05, 1.0), ry = rng.uniform(0.05, 1.0);
  a = convex_quad_on_ellipse(rng, cx, cy, rx, ry, rng.uniform(0.0, two_pi));
  const double reach = 0.5 * std::min(rx, ry);
  const double dx = rng.uniform(-reach, reach), dy = rng.uniform(-reach, reach);
  const double sx = rng.uniform(0.5, 1.5) * rx, sy = rng.uniform(0.5, 1.5) * ry;
  b = convex_quad_on_ellipse(rng, cx + dx, cy + dy, sx, sy, rng.uniform(0.0, two_pi));
}
}  // namespace

namespace {
// Gaussian blobs plus 25% uniform clutter in a 20^D box: cores, borders and noise.
template <int D>
std::vector<Eigen::Matrix<double, D, 1>> blob_points(long n, std::uint64_t seed) {
  doorgeom::random_engine rng(seed);
  std::vector<Eigen::Matrix<double, D, 1>> centres(8), pts;
  for (auto& c : centres)
    for (int d = 0; d < D; ++d) c[d] = rng.uniform(0.0, 20.0);
  for (long i = 0; i < n; ++i) {
    Eigen::Matrix<double, D, 1> p;
    if (rng.uniform01() < 0.25) {
      for (int d = 0; d < D; ++d) p[d] = rng.uniform(0.0, 20.0);
    } else {
      const auto& c = centres[rng.uniform_index(centres.size())];
      for (int d = 0; d < D; ++d) p[d] = c[d] + rng.normal(0.0, 0.8);
    }
    pts.push_back(p);
  }
  return pts;
}

template <int D>
int dump_dbscan_points(long n, std::uint64_t seed, double eps, std::size_t min_pts) {
  const auto pts = blob_points<D>(n, seed);
  const auto r = doorgeom::dbscan_points(pts, {eps, min_pts});
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (int d = 0; d < D; ++d) std::printf("%.17g ", pts[i][d]);
    std::printf("%d %d\n", r.labels[i], int(r.is_core[i]));
  }
  return 0;
}

int dump_dbscan_segments(const char* kind, long n, std::uint64_t seed, double eps,
                         std::size_t min_pts, const char* distance) {
  std::vector<doorgeom::segment2d> segs;
  if (std::strcmp(kind, "scenes") == 0)
    segs = doorgeom_test::tiled_fragment_scenes(static_cast<std::size_t>(n), seed);
  else
    segs = doorgeom_test::random_segments(static_cast<std::size_t>(n), seed, 400.0, 30.0);
  doorgeom::dbscan_result r;
  if (std::strcmp(distance, "standard") == 0)
    r = doorgeom::segment_dbscan(segs, {eps, min_pts}, doorgeom::standard_segment_distance{});
  else
    r = doorgeom::segment_dbscan(segs, {eps, min_pts}, doorgeom::modified_segment_distance{});
  for (std::size_t i = 0; i < segs.size(); ++i)
    std::printf("%.17g %.17g %.17g %.17g %d %d\n", segs[i].a.x(), segs[i].a.y(), segs[i].b.x(),
                segs[i].b.y(), r.labels[i], int(r.is_core[i]));
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc >= 7 && std::strcmp(argv[1], "dbscan_points") == 0) {
    const long dim = std::strtol(argv[2], nullptr, 10), n = std::strtol(argv[3], nullptr, 10);
    const std::uint64_t seed = std::strtoull(argv[4], nullptr, 10);
    const double eps = std::strtod(argv[5], nullptr);
    const auto min_pts = static_cast<std::size_t>(std::strtoul(argv[6], nullptr, 10));
    return dim == 3 ? dump_dbscan_points<3>(n, seed, eps, min_pts)
                    : dump_dbscan_points<2>(n, seed, eps, min_pts);
  }
  if (argc >= 8 && std::strcmp(argv[1], "dbscan_segments") == 0) {
    return dump_dbscan_segments(argv[2], std::strtol(argv[3], nullptr, 10),
                                std::strtoull(argv[4], nullptr, 10), std::strtod(argv[5], nullptr),
                                static_cast<std::size_t>(std::strtoul(argv[6], nullptr, 10)),
                                argv[7]);
  }
  if (argc < 4 || std::strcmp(argv[1], "iou") != 0) {
    std::fprintf(stderr,
                 "usage: %s iou N SEED | dbscan_points D N SEED EPS MIN_PTS | "
                 "dbscan_segments random|scenes N SEED EPS MIN_PTS standard|modified\n",
                 argv[0]);
    return 2;
  }
  const long n = std::strtol(argv[2], nullptr, 10);
  doorgeom::random_engine rng(std::strtoull(argv[3], nullptr, 10));
  for (long i = 0; i < n; ++i) {
    doorgeom::quad<double> a, b;
    random_quad_pair(rng, a, b);
    for (const auto& p : a) std::printf("%.17g %.17g ", p.x(), p.y());
    for (const auto& p : b) std::printf("%.17g %.17g ", p.x(), p.y());
    std::printf("%.17g\n", doorgeom::iou(a, b));
  }
  return 0;
}
