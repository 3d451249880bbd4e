// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <doorgeom/doorgeom.hpp>

TEST(smoke, iou_half_overlap) {
  const doorgeom::quad<double> a{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const doorgeom::quad<double> b{{{0.5, 0}, {1.5, 0}, {1.5, 1}, {0.5, 1}}};
  EXPECT_NEAR(doorgeom::iou(a, b), 1.0 / 3.0, 1e-12);
}
