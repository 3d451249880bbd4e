// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Procedural test images for the image front end (tests and benchmarks): anti-aliased convex
// quadrilaterals on a smooth background with their edges as ground-truth segments, optionally
// textured and noisy; step edges and a spiral. Deterministic for a seed (doorgeom::random_engine).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <doorgeom/core/image_view.hpp>
#include <doorgeom/core/random.hpp>
#include <doorgeom/core/segment.hpp>

namespace doorgeom::test_scenes {

struct scene {
  image<std::uint8_t> img;
  std::vector<segment2f> truth;  ///< the quads' edges (pixel centres at integers)
};

struct scene_params {
  int width = 640;
  int height = 480;
  int cols = 4;  ///< quads on a cols x rows grid, one per cell (no overlap)
  int rows = 3;
  double noise_sigma = 0.0;  ///< additive Gaussian noise, grey levels
  double texture = 0.0;      ///< amplitude of a smooth random texture, grey levels
  std::uint64_t seed = 1;
};

namespace detail {
// Smooth value noise at a cell size of `cell` pixels, in [-1, 1].
struct value_noise {
  int gw, gh, cell;
  std::vector<float> grid;
  value_noise(int w, int h, int cell_, random_engine& rng) : cell(cell_) {
    gw = w / cell + 2;
    gh = h / cell + 2;
    grid.resize(static_cast<std::size_t>(gw) * static_cast<std::size_t>(gh));
    for (float& g : grid) g = rng.uniform<float>(-1.0f, 1.0f);
  }
  float operator()(double x, double y) const {
    const double fx = x / cell, fy = y / cell;
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    const double tx = fx - ix, ty = fy - iy;
    const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
    auto g = [&](int a, int b) { return grid[static_cast<std::size_t>(b) * gw + a]; };
    const double top = g(ix, iy) * (1 - sx) + g(ix + 1, iy) * sx;
    const double bot = g(ix, iy + 1) * (1 - sx) + g(ix + 1, iy + 1) * sx;
    return static_cast<float>(top * (1 - sy) + bot * sy);
  }
};
}  // namespace detail

/// Quads scene (see the file comment).
inline scene quads(const scene_params& p) {
  random_engine rng(p.seed);
  scene s;
  const int w = p.width, h = p.height;
  std::vector<float> acc(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  const detail::value_noise tex_bg(w, h, 9, rng), tex_fg(w, h, 5, rng);
  const double g0 = rng.uniform(80.0, 110.0), gx = rng.uniform(-30.0, 30.0) / w,
               gy = rng.uniform(-30.0, 30.0) / h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      acc[static_cast<std::size_t>(y) * w + x] =
          static_cast<float>(g0 + gx * x + gy * y + p.texture * tex_bg(x, y));
  const double cw = static_cast<double>(w) / p.cols, ch = static_cast<double>(h) / p.rows;
  for (int r = 0; r < p.rows; ++r)
    for (int c = 0; c < p.cols; ++c) {
      const double cx = (c + 0.5) * cw + rng.uniform(-0.05, 0.05) * cw;
      const double cy = (r + 0.5) * ch + rng.uniform(-0.05, 0.05) * ch;
      const double hw = rng.uniform(0.25, 0.4) * cw, hh = rng.uniform(0.25, 0.4) * ch;
      const double ang = rng.uniform(-0.6, 0.6);
      const double ca = std::cos(ang), sa = std::sin(ang);
      // A mildly irregular convex quad: a rotated rectangle with jittered corners.
      std::array<vec2<double>, 4> q;
      const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        const double lx = sx[k] * hw * rng.uniform(0.85, 1.0),
                     ly = sy[k] * hh * rng.uniform(0.85, 1.0);
        q[static_cast<std::size_t>(k)] = {cx + ca * lx - sa * ly, cy + sa * lx + ca * ly};
      }
      double level = rng.uniform(20.0, 235.0);
      if (std::abs(level - g0) < 45) level = g0 + (level > g0 ? 45 : -45);
      const double amp = p.texture;
      double xmin = w, xmax = 0, ymin = h, ymax = 0;
      for (const auto& v : q) {
        xmin = std::min(xmin, v.x());
        xmax = std::max(xmax, v.x());
        ymin = std::min(ymin, v.y());
        ymax = std::max(ymax, v.y());
      }
      // Signed distance to the quad's boundary (positive inside): pixels more than a pixel from
      // it are fully in or out, only the others are supersampled.
      auto depth_in = [&](double px, double py) {
        double dmin = 1e300;
        for (int k = 0; k < 4; ++k) {
          const auto& a = q[static_cast<std::size_t>(k)];
          const auto& b = q[static_cast<std::size_t>((k + 1) % 4)];
          const double ex = b.x() - a.x(), ey = b.y() - a.y();
          dmin = std::min(dmin, (ex * (py - a.y()) - ey * (px - a.x())) / std::hypot(ex, ey));
        }
        return dmin;
      };
      auto inside = [&](double px, double py) {
        for (int k = 0; k < 4; ++k) {
          const auto& a = q[static_cast<std::size_t>(k)];
          const auto& b = q[static_cast<std::size_t>((k + 1) % 4)];
          if ((b.x() - a.x()) * (py - a.y()) - (b.y() - a.y()) * (px - a.x()) < 0) return false;
        }
        return true;
      };
      for (int y = std::max(0, int(ymin) - 1); y <= std::min(h - 1, int(ymax) + 1); ++y)
        for (int x = std::max(0, int(xmin) - 1); x <= std::min(w - 1, int(xmax) + 1); ++x) {
          const double dd = depth_in(x, y);
          if (dd < -1.0) continue;
          int n_in = dd > 1.0 ? 16 : 0;
          if (dd <= 1.0)
            for (int sy4 = 0; sy4 < 4; ++sy4)
              for (int sx4 = 0; sx4 < 4; ++sx4)
                n_in += inside(x - 0.375 + 0.25 * sx4, y - 0.375 + 0.25 * sy4) ? 1 : 0;
          if (n_in == 0) continue;
          float& v = acc[static_cast<std::size_t>(y) * w + x];
          const double fg = level + amp * tex_fg(x, y);
          v = static_cast<float>(v + (fg - v) * n_in / 16.0);
        }
      for (int k = 0; k < 4; ++k) {
        const auto& a = q[static_cast<std::size_t>(k)];
        const auto& b = q[static_cast<std::size_t>((k + 1) % 4)];
        s.truth.emplace_back(static_cast<float>(a.x()), static_cast<float>(a.y()),
                             static_cast<float>(b.x()), static_cast<float>(b.y()));
      }
    }
  s.img.resize(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double v = acc[static_cast<std::size_t>(y) * w + x];
      if (p.noise_sigma > 0) v += rng.normal(0.0, p.noise_sigma);
      s.img(x, y) = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  return s;
}

/// A vertical step edge at x = edge_x - 0.5 (columns < edge_x dark, the rest bright).
inline image<std::uint8_t> step_edge(int w, int h, int edge_x, std::uint8_t dark = 50,
                                     std::uint8_t bright = 200) {
  image<std::uint8_t> img(w, h, dark);
  for (int y = 0; y < h; ++y)
    for (int x = edge_x; x < w; ++x) img(x, y) = bright;
  return img;
}

/// A bright Archimedean spiral band (r = a + b theta) winding `turns` times around the centre.
inline image<std::uint8_t> spiral(int w, int h, double turns) {
  image<std::uint8_t> img(w, h, 40);
  const double cx = w / 2.0, cy = h / 2.0, rmax = 0.48 * std::min(w, h);
  const double b = rmax / (turns * 6.283185307179586);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = x - cx, dy = y - cy, r = std::hypot(dx, dy);
      if (r > rmax) continue;
      double t = std::atan2(dy, dx);
      if (t < 0) t += 6.283185307179586;
      // Distance (in turns) to the nearest arm; the band covers half of each turn.
      const double k = (r / b - t) / 6.283185307179586;
      const double frac = k - std::floor(k);
      if (frac < 0.5) img(x, y) = 210;
    }
  return img;
}

}  // namespace doorgeom::test_scenes
