// SPDX-License-Identifier: BSD-3-Clause
// Proves that the image front end's hot paths allocate nothing once their workspace has seen an
// image of the same size: the global operator new is replaced by a counting one (for the whole
// test binary; counting costs one relaxed atomic increment).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <doorgeom/image/canny.hpp>
#include <doorgeom/image/gaussian.hpp>
#include <doorgeom/image/lsd.hpp>

#include "image_scenes.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// GCC pairs the replaced operator new with free() below and warns; the pairing is the point.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace doorgeom;

namespace {
volatile std::uintptr_t g_sink = 0;
long allocations() { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace

TEST(image_alloc, counting_hook_sees_allocations) {
  const long before = allocations();
  std::vector<int> v(100);
  g_sink = reinterpret_cast<std::uintptr_t>(v.data());  // keep the allocation observable
  EXPECT_GE(allocations() - before, 1);  // the hook is live: the tests below can fail
}

TEST(image_alloc, lsd_same_size_allocates_nothing) {
  test_scenes::scene_params sp;
  sp.width = 320;
  sp.height = 240;
  sp.texture = 25;
  sp.noise_sigma = 3;
  const auto first = test_scenes::quads(sp);
  sp.seed = 99;  // another image of the same size, with different content
  sp.texture = 5;
  sp.noise_sigma = 8;
  const auto second = test_scenes::quads(sp);
  lsd_workspace ws;
  const lsd_params p;
  const std::size_t n1 = detect_line_segments<std::uint8_t>(first.img.view(), p, ws).size();
  ASSERT_GT(n1, 0u);
  const long before = allocations();
  std::size_t total = 0;
  for (int i = 0; i < 2; ++i) {
    total += detect_line_segments<std::uint8_t>(first.img.view(), p, ws).size();
    total += detect_line_segments<std::uint8_t>(second.img.view(), p, ws).size();
  }
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_GT(total, 2 * n1);
}

TEST(image_alloc, gaussian_and_canny_same_size_allocate_nothing) {
  test_scenes::scene_params sp;
  sp.width = 320;
  sp.height = 240;
  const auto sc = test_scenes::quads(sp);
  image<std::uint8_t> out(sc.img.width(), sc.img.height());
  gaussian_workspace gws;
  canny_workspace cws;
  gaussian_blur<std::uint8_t>(sc.img.view(), out.view(), gaussian_params{}, gws);
  canny(sc.img.view(), out.view(), canny_params{}, cws);
  const long before = allocations();
  for (int i = 0; i < 3; ++i) {
    gaussian_blur<std::uint8_t>(sc.img.view(), out.view(), gaussian_params{}, gws);
    canny(sc.img.view(), out.view(), canny_params{}, cws);
  }
  EXPECT_EQ(allocations() - before, 0);
}
