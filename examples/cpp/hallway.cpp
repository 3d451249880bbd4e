// SPDX-License-Identifier: BSD-3-Clause
// Doorways along a hallway from a sweep of colour + depth frames (README, "Calling the
// detectors"). The 12 frames are rendered by doorgeom's scene generator (a recessed, coloured
// door); with your own data each frame's views point at your buffers.
#include <cstdio>
#include <vector>

#include <doorgeom/doorgeom.hpp>
#include <doorgeom/synth.hpp>

namespace dg = doorgeom;

int main() {
  std::vector<dg::synth::frame> rendered;
  for (std::size_t k = 0; k < 12; ++k)
    rendered.push_back(dg::synth::render(dg::synth::presets::make("hallway_cases", 1, k)));

  // Frames in capture order: colour (8-bit, 3 channels) and depth (float metres, any size).
  dg::hallway_sweep sweep;
  for (const auto& f : rendered) {
    dg::hallway_frame h;
    h.colour = dg::rgb8_view(reinterpret_cast<const std::uint8_t*>(f.rgb.data()), f.rgb.width(),
                             f.rgb.height(), 3);
    h.depth = f.depth.view();
    sweep.frames.push_back(h);
  }
  sweep.colour_camera = rendered[0].camera;
  // Optional: the depth camera's intrinsics and pose in the colour camera (else depth is scaled).
  sweep.calibration = dg::depth_calibration{rendered[0].depth_camera, rendered[0].T_camera_depth};

  auto hall = dg::detect_hallway_doorways(sweep);  // or dg::hallway_doorway_params::paper()
  for (const auto& d : hall.doorways)
    std::printf("doorway: %.2f to %.2f m along the wall, %.2f m deeper\n", d.x0_m, d.x1_m,
                d.depth_offset_m);
  std::printf("%zu doorway(s) in %zu frames\n", hall.doorways.size(), sweep.frames.size());
  return 0;
}
