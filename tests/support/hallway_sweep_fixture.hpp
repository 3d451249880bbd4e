// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A hand-made hallway sweep for the hallway doorway detector's tests and benchmarks: a textured
// wall (smooth value noise plus dark square markers) with an optional door region of its own
// colour and depth (its texture moving with parallax), seen by a 320x240 colour camera and a 60x60
// depth camera covering the same view, frames `step_px` apart. Everything is known exactly: the
// offsets, the door's columns in the panorama (frame 0 at column 0 when travelling right).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <doorgeom/core/random.hpp>
#include <doorgeom/detect/hallway_doorway_detector.hpp>

namespace doorgeom::test {

struct hallway_fixture {
  int width = 320, height = 240, frames = 8, step_px = 100;
  int door_x0 = 420, door_x1 = 620;   ///< door columns in wall coordinates
  double wall_m = 0.7, door_m = 0.8;  ///< depths
  std::uint8_t wall_rgb[3] = {180, 175, 170}, door_rgb[3] = {60, 80, 150};
  double door_texture = 0.0;  ///< texture amplitude on the leaf (0: a plain painted leaf)
  bool markers = true;
  int direction = +1;        ///< +1: frame k+1 shows the wall further to the right
  double exposure_step = 0;  ///< frame k is scaled by 1 + exposure_step * (k % 3 - 1)
  std::uint64_t seed = 1;

  std::vector<std::vector<std::uint8_t>> rgb;
  std::vector<image<float>> depth;

  int wall_width() const { return width + step_px * (frames - 1); }
  bool in_door(int x) const { return x >= door_x0 && x < door_x1; }

  void build() {
    const int W = wall_width(), H = height;
    // smooth texture: bilinear value noise on a 16 px lattice
    random_engine rng(seed);
    const int gw = W / 16 + 2, gh = H / 16 + 2;
    std::vector<double> lattice(static_cast<std::size_t>(gw * gh));
    for (double& v : lattice) v = rng.uniform(-1.0, 1.0);
    std::vector<double> tex(static_cast<std::size_t>(W) * H);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const double fx = x / 16.0, fy = y / 16.0;
        const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
        const double ax = fx - ix, ay = fy - iy;
        auto L = [&](int i, int j) { return lattice[static_cast<std::size_t>(j * gw + i)]; };
        tex[static_cast<std::size_t>(y) * W + x] =
            (1 - ay) * ((1 - ax) * L(ix, iy) + ax * L(ix + 1, iy)) +
            ay * ((1 - ax) * L(ix, iy + 1) + ax * L(ix + 1, iy + 1));
      }
    rgb.assign(static_cast<std::size_t>(frames), {});
    depth.assign(static_cast<std::size_t>(frames), {});
    const int dw = width / 4 + 4, dh = height / 4;  // depth camera: a little wider, lower res
    for (int k = 0; k < frames; ++k) {
      const int off = direction > 0 ? k * step_px : (frames - 1 - k) * step_px;
      const double gain = 1 + exposure_step * (k % 3 - 1);
      std::vector<std::uint8_t>& im = rgb[static_cast<std::size_t>(k)];
      im.assign(static_cast<std::size_t>(width) * height * 3, 0);
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const int wx = x + off;
          const bool door = in_door(wx);
          bool marker = false;
          if (markers && !door) {
            const int mx = wx % 130, my = y - (90 + (wx / 130) % 3 * 10);
            marker = mx >= 40 && mx < 70 && my >= 0 && my < 30;
          }
          for (int c = 0; c < 3; ++c) {
            const double base = marker ? 20.0 : (door ? door_rgb[c] : wall_rgb[c]);
            // the recessed leaf moves less than the wall (parallax: shift = f T / z)
            const int tx = door ? std::min(W - 1, static_cast<int>(x + off * wall_m / door_m)) : wx;
            const double amp = door ? door_texture : 12.0;
            const double v = gain * (base + amp * tex[static_cast<std::size_t>(y) * W + tx]);
            im[(static_cast<std::size_t>(y) * width + x) * 3 + c] =
                static_cast<std::uint8_t>(std::lround(std::fmin(255.0, std::fmax(0.0, v))));
          }
        }
      image<float>& d = depth[static_cast<std::size_t>(k)];
      d.resize(dw, dh);
      for (int y = 0; y < dh; ++y)
        for (int x = 0; x < dw; ++x) {
          const int cx = static_cast<int>((x + 0.5) * width / dw);
          d(x, y) = static_cast<float>(in_door(cx + off) ? door_m : wall_m);
        }
    }
  }

  hallway_sweep sweep() const {
    hallway_sweep s;
    for (int k = 0; k < frames; ++k) {
      hallway_frame f;
      f.colour = rgb8_view(rgb[static_cast<std::size_t>(k)].data(), width, height, 3);
      f.depth = depth[static_cast<std::size_t>(k)].view();
      s.frames.push_back(f);
    }
    s.colour_camera = pinhole_camerad::from_hfov(width, height, 1.0471975511965976);
    return s;
  }
};

}  // namespace doorgeom::test
