// SPDX-License-Identifier: BSD-3-Clause
// Writes doorgeom results on seeded random inputs to stdout, for the Python peer checks in this
// folder (Shapely, scikit-learn). Usage: doorgeom_peer_dump iou N SEED
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <doorgeom/doorgeom.hpp>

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

int main(int argc, char** argv) {
  if (argc < 4 || std::strcmp(argv[1], "iou") != 0) {
    std::fprintf(stderr, "usage: %s iou N SEED\n", argv[0]);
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
