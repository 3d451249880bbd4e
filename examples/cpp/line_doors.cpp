// SPDX-License-Identifier: BSD-3-Clause
// Doors in one grayscale image by the line-segment door detector (README, "Calling the
// detectors"). usage: example_line_doors IMAGE.png
// The image is read with the tools' PNG reader; any 8-bit gray buffer works the same way.
#include <cstdio>

#include <doorgeom/doorgeom.hpp>

#include "image_io.hpp"

namespace dg = doorgeom;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: example_line_doors IMAGE.png\n");
    return 2;
  }
  dg::tool::loaded_image file;
  std::string error;
  if (!dg::tool::read_image(argv[1], file, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  const dg::image<std::uint8_t> pixels = dg::tool::to_gray8(file);

  // An 8-bit grayscale view of your image (stride in pixels), then the detector.
  dg::image_view<const std::uint8_t> gray(pixels.data(), pixels.width(), pixels.height(),
                                          pixels.width());
  // The paper's method: detect_line_doors(gray, dg::line_door_params::paper(),
  //                                        dg::line_door_frontend_params::paper())
  auto lines = dg::detect_line_doors(gray);
  for (const auto& d : lines.doors) {
    std::printf("door: confidence %.2f, corners", d.confidence);
    for (const auto& c : d.corners) std::printf(" (%.0f, %.0f)", c.x(), c.y());
    std::printf("\n");
  }
  std::printf("%zu door(s) in %dx%d\n", lines.doors.size(), gray.width(), gray.height());
  return 0;
}
