// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Errors in two tiers.
///
/// `DOORGEOM_CHECK(cond, msg)` is always on: it guards a public precondition and throws
/// doorgeom::invalid_argument (a std::invalid_argument) whose message names the parameter.
/// `DOORGEOM_ASSERT(cond)` guards internal invariants and compiles away unless
/// `DOORGEOM_ENABLE_ASSERTS` is defined or `NDEBUG` is not.
/// The library never prints (a failed internal assertion, a bug, is the one exception); degenerate
/// *data* (no segments, NaN depth, empty images) is not an error and yields an empty or documented
/// result instead.

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace doorgeom {

/// Thrown for a broken precondition on a parameter; what() starts with "doorgeom: ".
class invalid_argument : public std::invalid_argument {
 public:
  explicit invalid_argument(const std::string& what) : std::invalid_argument("doorgeom: " + what) {}
};

namespace detail {
[[noreturn]] inline void throw_invalid_argument(const char* message) {
  throw ::doorgeom::invalid_argument(message);
}
[[noreturn]] inline void throw_invalid_argument(const std::string& message) {
  throw ::doorgeom::invalid_argument(message);
}
[[noreturn]] inline void assert_failed(const char* condition, const char* file, int line) noexcept {
  std::fprintf(stderr, "doorgeom: internal assertion failed: %s (%s:%d)\n", condition, file, line);
  std::abort();
}
}  // namespace detail

}  // namespace doorgeom

/// Always-on precondition check. `message` should name the parameter, e.g.
/// `DOORGEOM_CHECK(eps > 0, "eps must be > 0")`.
#define DOORGEOM_CHECK(cond, message)                                 \
  do {                                                                \
    if (!(cond)) ::doorgeom::detail::throw_invalid_argument(message); \
  } while (false)

#if defined(DOORGEOM_ENABLE_ASSERTS) || !defined(NDEBUG)
/// Internal invariant: on in Debug builds and wherever DOORGEOM_ENABLE_ASSERTS is defined, also
/// under NDEBUG (the standard `assert` would vanish there). A failure is a bug in doorgeom: it
/// reports the condition and its place on stderr and aborts.
#define DOORGEOM_ASSERT(cond) \
  ((cond) ? static_cast<void>(0) : ::doorgeom::detail::assert_failed(#cond, __FILE__, __LINE__))
#else
#define DOORGEOM_ASSERT(cond) static_cast<void>(0)
#endif
