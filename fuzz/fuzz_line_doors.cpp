// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: LSD and the line-door detector (detect/line_door_detector.hpp: Gaussian, LSD,
// the edge pass, Canny, the door search) on small random grey images. Bytes: width - 1 and
// height - 1 (each 0..63), a preset bit, then the pixels (missing ones are 0). The detector must
// return (possibly no doors) for every image; it never throws on data.
#include <cstddef>
#include <cstdint>

#include <doorgeom/detect/line_door_detector.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const int w = 1 + (data[0] & 63), h = 1 + (data[1] & 63);
  const bool paper = data[2] & 1;
  doorgeom::image<std::uint8_t> img(w, h, 0);
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  for (std::size_t i = 0; i < n && 3 + i < size; ++i) img.data()[i] = data[3 + i];
  static doorgeom::line_door_detector_workspace ws;  // reused, as a robot would
  doorgeom::line_door_result<float> out;
  const doorgeom::image_view<const std::uint8_t> view(img.view());
  if (paper)
    doorgeom::detect_line_doors(view, doorgeom::line_door_params::paper(),
                                doorgeom::line_door_frontend_params::paper(), ws, out);
  else
    doorgeom::detect_line_doors(view, doorgeom::line_door_params{},
                                doorgeom::line_door_frontend_params{}, ws, out);
  (void)doorgeom::detect_line_segments(view, doorgeom::lsd_params{});
  return 0;
}
