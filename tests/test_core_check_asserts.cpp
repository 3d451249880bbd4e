// SPDX-License-Identifier: BSD-3-Clause
// DOORGEOM_ENABLE_ASSERTS turns DOORGEOM_ASSERT on even under NDEBUG (the test binaries are
// Release builds, so NDEBUG is defined here): the condition is evaluated and a failure aborts with
// the condition in the message.
#ifndef NDEBUG
#define NDEBUG 1
#endif
#define DOORGEOM_ENABLE_ASSERTS 1
#include <gtest/gtest.h>

#include <doorgeom/core/check.hpp>

TEST(core_check, enable_asserts_works_under_ndebug) {
  int side = 0;
  DOORGEOM_ASSERT((++side, true));
  EXPECT_EQ(side, 1);
  EXPECT_DEATH(DOORGEOM_ASSERT(side == 2), "internal assertion failed: side == 2");
}
