// SPDX-License-Identifier: BSD-3-Clause
// Open doors and doorways from a colour image and a depth image (README, "Calling the
// detectors"). The frame is rendered by doorgeom's scene generator; with your own data the two
// views point at your buffers.
#include <cstdio>

#include <doorgeom/doorgeom.hpp>
#include <doorgeom/synth.hpp>

namespace dg = doorgeom;

int main() {
  const dg::synth::frame f = dg::synth::render(dg::synth::presets::make("open_doors_rgbd", 7, 4));

  // Interleaved 8-bit RGB and a depth image of the same size (float metres or uint16
  // millimetres, metric or relative; NaN / 0 = missing).
  dg::interleaved_view<const std::uint8_t> rgb(reinterpret_cast<const std::uint8_t*>(f.rgb.data()),
                                               f.rgb.width(), f.rgb.height(), 3);
  dg::image_view<const float> depth = f.depth.view();
  auto rgbd = dg::detect_rgbd_doors<float>(rgb, depth);  // or dg::rgbd_door_params::paper()
  for (const auto& d : rgbd.doors)
    std::printf("door: score %.2f, %zu corners, doorway %s\n", d.score, d.polygon.size(),
                d.has_doorway ? "yes" : "no");
  std::printf("%zu door(s) in %dx%d\n", rgbd.doors.size(), rgb.width(), rgb.height());
  return 0;
}
