// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Hand-built colour + depth frames for the RGB + depth door detector's tests: a fronto-parallel
// wall with a floor, doorways (optionally with a half-open leaf) and windows whose depths are
// known exactly, so every stage's answer is known.
//
//   wall: depth `wall_m`, grey 170; floor from row `floor_row` down: depth wall_m * (floor_row -
//   horizon) / (y - horizon) (a floor seen from a level camera), grey 110; a doorway [x0, x1] x
//   [top, floor_row): the room behind at `room_m` (grey 60) and the floor continuing through it;
//   a window [x0, x1] x [top, bottom]: the outside at `room_m` (grey 230).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <doorgeom/core/image_view.hpp>

namespace doorgeom::test {

struct rgbd_box {
  int x0 = 0, x1 = 0, top = 0, bottom = 0;
};

struct rgbd_scene {
  int width = 600, height = 400;
  float wall_m = 3.0f, room_m = 7.0f;
  int floor_row = 330, horizon = 200;
  std::vector<rgbd_box> doorways;  ///< bottom ignored: doorways reach the floor
  std::vector<rgbd_box> windows;
  /// A step at a doorway's foot (the thesis' Fig. 5.2 case): the floor seen through the doorway
  /// is hidden and the room's depth reaches down to the floor row.
  bool doorway_floor_hidden = false;

  image<std::uint8_t> rgb;  // interleaved RGB
  image<float> depth;

  float floor_depth(int y) const {
    return wall_m * float(floor_row - horizon) / float(std::max(1, y - horizon));
  }
  void render() {
    rgb.resize(width * 3, height);
    depth.resize(width, height);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        float d = wall_m;
        int g = 170;
        if (y >= floor_row) d = floor_depth(y), g = 110;
        for (const rgbd_box& b : doorways)
          if (x >= b.x0 && x <= b.x1 && y >= b.top && y < floor_row) {
            const float fl = floor_depth(y);
            const bool floor_seen = !doorway_floor_hidden && y > horizon && fl < room_m;
            d = floor_seen ? fl : room_m;
            g = floor_seen ? 110 : 60;
          }
        for (const rgbd_box& b : windows)
          if (x >= b.x0 && x <= b.x1 && y >= b.top && y <= b.bottom) d = room_m, g = 230;
        depth(x, y) = d;
        for (int c = 0; c < 3; ++c) rgb(3 * x + c, y) = static_cast<std::uint8_t>(g);
      }
  }
  interleaved_view<const std::uint8_t> colour() const {
    return interleaved_view<const std::uint8_t>(rgb.data(), width, height, 3);
  }
};

/// A 600x400 frame with one doorway [250, 350] from row 80 down to the floor and one window
/// [430, 530] x [110, 220].
inline rgbd_scene doorway_and_window() {
  rgbd_scene s;
  s.doorways.push_back({250, 350, 80, 0});
  s.windows.push_back({430, 530, 110, 220});
  s.render();
  return s;
}

}  // namespace doorgeom::test
