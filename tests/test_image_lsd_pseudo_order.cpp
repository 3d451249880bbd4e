// SPDX-License-Identifier: BSD-3-Clause
// LSD step 3, pseudo-ordering (IPOL 2012 §4.3; detail/lsd/pseudo_order.hpp): pixels by decreasing
// |g| in n_bins equal bins over [0, max |g|], raster order within a bin, the maximum in the top
// bin.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include <doorgeom/detail/lsd/pseudo_order.hpp>

#include "lsd_grid_fixture.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_pseudo_order {

using namespace doorgeom;

namespace {

// Pixels 0..n-1 of row 0 of a grid are the candidates, with magnitudes `mags`.
detail::lsd_grid row_of(const std::vector<float>& mags) {
  auto g = test_lsd::empty_grid(static_cast<int>(mags.size()) + 1, 2);
  g.n_defined = mags.size();
  for (std::size_t x = 0; x < mags.size(); ++x) {
    test_lsd::set_pixel(g, static_cast<int>(x), 0, 0.0, mags[x]);
    g.candidates[x] = test_lsd::at(g, static_cast<int>(x), 0);
    g.max_mag = std::max(g.max_mag, mags[x]);
  }
  return g;
}

std::vector<int> visiting_order(const detail::lsd_grid& g, int n_bins) {
  detail::lsd_ordering o;
  detail::prepare_ordering(o, g.candidates.size());
  detail::pseudo_order(g, n_bins, o);
  std::vector<int> xs;
  for (std::size_t c = 0; c < g.n_defined; ++c) xs.push_back(o.order[c] - test_lsd::at(g, 0, 0));
  return xs;
}

}  // namespace

TEST(image_lsd_pseudo_order, decreasing_bins_raster_within_a_bin) {
  // max 8, 4 bins of width 2: bins 0, 3 (8 clamped), 1, 2, 1, 0, 3 (7.9), 2.
  const auto g = row_of({1.0f, 8.0f, 2.5f, 5.0f, 3.9f, 0.5f, 7.9f, 4.0f});
  EXPECT_EQ(visiting_order(g, 4), (std::vector<int>{1, 6, 3, 7, 2, 4, 0, 5}));
}

TEST(image_lsd_pseudo_order, one_bin_keeps_raster_order_and_many_bins_sort) {
  const auto g = row_of({1.0f, 8.0f, 2.5f, 5.0f, 3.9f, 0.5f, 7.9f, 4.0f});
  EXPECT_EQ(visiting_order(g, 1), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  // 1024 bins separate every magnitude here: a full sort by decreasing |g|.
  EXPECT_EQ(visiting_order(g, 1024), (std::vector<int>{1, 6, 3, 7, 4, 2, 0, 5}));
}

}  // namespace test_image_lsd_pseudo_order
