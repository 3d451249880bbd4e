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
// A random convex quadrilateral: four points on a jittered ellipse at sorted angles, which are
// always in convex position, with random centre, size and rotation; corners counter-clockwise.
doorgeom::quad<double> random_convex_quad(doorgeom::random_engine& rng, double spread) {
  const double cx = rng.uniform(-spread, spread), cy = rng.uniform(-spread, spread);
  const double rx = rng.uniform(0.05, 1.0) * spread, ry = rng.uniform(0.05, 1.0) * spread;
  const double rot = rng.uniform(0.0, 2 * 3.141592653589793);
  double ang[4];
  for (double& a : ang) a = rng.uniform(0.0, 2 * 3.141592653589793);
  std::sort(ang, ang + 4);
  doorgeom::quad<double> q;
  for (int i = 0; i < 4; ++i) {
    const double x = rx * std::cos(ang[i]), y = ry * std::sin(ang[i]);
    q[static_cast<std::size_t>(i)] = {cx + x * std::cos(rot) - y * std::sin(rot),
                                      cy + x * std::sin(rot) + y * std::cos(rot)};
  }
  return q;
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
    const auto a = random_convex_quad(rng, 1.0), b = random_convex_quad(rng, 1.0);
    for (const auto& p : a) std::printf("%.17g %.17g ", p.x(), p.y());
    for (const auto& p : b) std::printf("%.17g %.17g ", p.x(), p.y());
    std::printf("%.17g\n", doorgeom::iou(a, b));
  }
  return 0;
}
