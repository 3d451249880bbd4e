// SPDX-License-Identifier: BSD-3-Clause
// core_demo: the doorgeom core in one page. A raw 8-bit buffer (as a camera driver hands it over)
// is viewed without a copy, a door outline is compared with its ground truth (IoU, and the
// monocular-depth thesis' area scores), and both are drawn into a PNG.
//
// usage: core_demo [OUT.png]     (default: core_demo.png)
#include <cstdio>
#include <string>
#include <vector>

#include <doorgeom/doorgeom.hpp>

#include "draw.hpp"
#include "image_io.hpp"

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "core_demo.png";
  const int w = 320, h = 240;

  // 1. A driver's buffer: a grey wall with a darker door, rows padded to 336 bytes.
  const int stride = 336;
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(stride) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool door = x >= 120 && x < 190 && y >= 50 && y < 220;
      buffer[static_cast<std::size_t>(y) * stride + x] = door ? 70 : (y >= 220 ? 120 : 170);
    }
  const doorgeom::image_view<const std::uint8_t> view(buffer.data(), w, h, stride);  // no copy

  // 2. A detected door (corners in any order: here a bow-tie order) against the truth.
  using q = doorgeom::quad<double>;
  const q truth{{{120, 50}, {189, 50}, {189, 219}, {120, 219}}};
  const q detected{{{123, 47}, {186, 226}, {192, 52}, {118, 221}}};
  q ordered;
  doorgeom::order_quad(detected, ordered);
  const double iou = doorgeom::iou(detected, truth);
  const auto area = doorgeom::area_metrics(std::vector<q>{detected}, std::vector<q>{truth});
  const auto match =
      doorgeom::match_detections(std::vector<q>{detected}, std::vector<q>{truth}, 0.5);

  std::printf("image %dx%d viewed in place (stride %td), door pixel value %d\n", view.width(),
              view.height(), view.stride(), int(view(150, 130)));
  std::printf("IoU(detected, truth)         = %.4f\n", iou);
  std::printf(
      "thesis area scores (§5.2)    : accuracy %.3f  precision %.3f  recall %.3f  F1 %.3f\n",
      area.accuracy, area.precision, area.recall, area.f1);
  std::printf("one-to-one match at IoU 0.5  : TP %zu  FP %zu  FN %zu\n",
              match.counts.true_positives, match.counts.false_positives,
              match.counts.false_negatives);

  // 3. Picture: the image, truth in green, detection (re-ordered into a convex quad) in magenta.
  doorgeom::tool::canvas c(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t v = view(x, y);
      c.put(x, y, {v, v, v});
    }
  c.polygon(truth, {40, 200, 40}, 3);
  c.fill_convex(ordered, {230, 40, 200}, 0.25);
  c.polygon(ordered, {230, 40, 200}, 1);
  if (!doorgeom::tool::write_png_rgb8(out, w, h, c.pixels.data())) {
    std::fprintf(stderr, "core_demo: cannot write %s\n", out.c_str());
    return 2;
  }
  std::printf("picture written to %s\n", out.c_str());
  return 0;
}
