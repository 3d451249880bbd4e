// SPDX-License-Identifier: BSD-3-Clause
// doorgeom/core/check.hpp: DOORGEOM_CHECK throws doorgeom::invalid_argument (a
// std::invalid_argument) whose message starts with "doorgeom: " and names the parameter; the
// condition is evaluated once and the message only on failure; DOORGEOM_ASSERT compiles away in
// release builds and aborts in debug builds.
#include <gtest/gtest.h>

#include <doorgeom/core/check.hpp>

#include <stdexcept>
#include <string>
#include <type_traits>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_core_check {

namespace {
int checked_half(int n) {
  DOORGEOM_CHECK(n % 2 == 0, "n must be even");
  return n / 2;
}
std::string message_with_counter(int& calls) {
  ++calls;
  return "eps must be > 0";
}
}  // namespace

TEST(core_check, exception_type_and_message) {
  static_assert(std::is_base_of<std::invalid_argument, doorgeom::invalid_argument>::value, "");
  EXPECT_EQ(checked_half(4), 2);
  EXPECT_THROW((void)checked_half(3), doorgeom::invalid_argument);
  EXPECT_THROW((void)checked_half(3), std::invalid_argument);  // catchable as the standard type
  try {
    checked_half(5);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "doorgeom: n must be even");
  }
  const doorgeom::invalid_argument direct(std::string("x must be finite"));
  EXPECT_STREQ(direct.what(), "doorgeom: x must be finite");
}

TEST(core_check, throw_helpers_take_c_and_std_strings) {
  EXPECT_THROW((void)doorgeom::detail::throw_invalid_argument("a"), doorgeom::invalid_argument);
  try {
    doorgeom::detail::throw_invalid_argument(std::string("width must be >= 0"));
  } catch (const doorgeom::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "doorgeom: width must be >= 0");
  }
}

TEST(core_check, condition_once_message_lazily) {
  int evaluated = 0, messages = 0;
  DOORGEOM_CHECK((++evaluated, true), message_with_counter(messages));
  EXPECT_EQ(evaluated, 1);
  EXPECT_EQ(messages, 0);  // no message built on success
  EXPECT_THROW(DOORGEOM_CHECK((++evaluated, false), message_with_counter(messages)),
               doorgeom::invalid_argument);
  EXPECT_EQ(evaluated, 2);
  EXPECT_EQ(messages, 1);
}

TEST(core_check, macros_are_single_statements) {
  // Usable as the body of an unbraced if/else (do { } while (false)).
  int x = 0;
  if (x == 0)
    DOORGEOM_CHECK(true, "unreachable");
  else
    x = 1;
  if (x == 0)
    DOORGEOM_ASSERT(x == 0);
  else
    x = 2;
  EXPECT_EQ(x, 0);
}

TEST(core_check, assert_follows_the_build_mode) {
#if defined(DOORGEOM_ENABLE_ASSERTS) || !defined(NDEBUG)
  EXPECT_DEATH(DOORGEOM_ASSERT(1 + 1 == 3), "");
  int side = 0;
  DOORGEOM_ASSERT((++side, true));
  EXPECT_EQ(side, 1);
#else
  int side = 0;
  DOORGEOM_ASSERT((++side, false));  // compiled away: neither evaluated nor aborting
  EXPECT_EQ(side, 0);
#endif
}

}  // namespace test_core_check
