// SPDX-License-Identifier: BSD-3-Clause
#include <cstdio>

#include <doorgeom/doorgeom.hpp>

int main() {
  const doorgeom::quad<double> a{{{0, 0}, {1, 0}, {1, 2}, {0, 2}}};
  const doorgeom::quad<double> b{{{0.5, 0}, {1.5, 0}, {1.5, 2}, {0.5, 2}}};
  const double v = doorgeom::iou(a, b);
  std::printf("doorgeom %s iou %.6f\n", DOORGEOM_VERSION_STRING, v);
  return (v > 0.333 && v < 0.334) ? 0 : 1;
}
