// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Drawing on an interleaved 8-bit RGB canvas for the tools' overlay pictures.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <doorgeom/core/types.hpp>

namespace doorgeom::tool {

struct rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct canvas {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // interleaved RGB

  canvas() = default;
  canvas(int w, int h, rgb fill = {}) : width(w), height(h), pixels(3 * std::size_t(w) * h) {
    for (std::size_t i = 0; i < pixels.size(); i += 3) {
      pixels[i] = fill.r;
      pixels[i + 1] = fill.g;
      pixels[i + 2] = fill.b;
    }
  }
  void put(int x, int y, rgb c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    std::uint8_t* p = &pixels[3 * (std::size_t(y) * width + x)];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
  /// A line of the given thickness (pixels) from a to b, sampled at half-pixel steps.
  void line(double x0, double y0, double x1, double y1, rgb c, int thickness = 1) {
    if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1))
      return;
    const double len = std::hypot(x1 - x0, y1 - y0);
    const int steps = std::max(1, static_cast<int>(std::min(len, 1e5) * 2));
    const int r = thickness / 2;
    for (int i = 0; i <= steps; ++i) {
      const double t = double(i) / steps;
      const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
      const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) put(x + dx, y + dy, c);
    }
  }
  template <class Points>
  void polygon(const Points& pts, rgb c, int thickness = 2) {
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = pts[i];
      const auto& b = pts[(i + 1) % n];
      line(double(a.x()), double(a.y()), double(b.x()), double(b.y()), c, thickness);
    }
  }
  /// Blend a filled convex polygon with opacity alpha (scanline by point-in-polygon test).
  template <class Points>
  void fill_convex(const Points& pts, rgb c, double alpha) {
    if (pts.size() < 3) return;
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const auto& p : pts) {
      xmin = std::min(xmin, double(p.x()));
      xmax = std::max(xmax, double(p.x()));
      ymin = std::min(ymin, double(p.y()));
      ymax = std::max(ymax, double(p.y()));
    }
    const int x0 = std::max(0, int(std::floor(xmin))),
              x1 = std::min(width - 1, int(std::ceil(xmax)));
    const int y0 = std::max(0, int(std::floor(ymin))),
              y1 = std::min(height - 1, int(std::ceil(ymax)));
    const std::size_t n = pts.size();
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        int pos = 0, neg = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const auto& a = pts[i];
          const auto& b = pts[(i + 1) % n];
          const double cr = (double(b.x()) - a.x()) * (y - double(a.y())) -
                            (double(b.y()) - a.y()) * (x - double(a.x()));
          pos += cr > 0;
          neg += cr < 0;
        }
        if (pos && neg) continue;
        std::uint8_t* p = &pixels[3 * (std::size_t(y) * width + x)];
        p[0] = static_cast<std::uint8_t>((1 - alpha) * p[0] + alpha * c.r);
        p[1] = static_cast<std::uint8_t>((1 - alpha) * p[1] + alpha * c.g);
        p[2] = static_cast<std::uint8_t>((1 - alpha) * p[2] + alpha * c.b);
      }
  }
};

/// Base64 (RFC 4648, with padding) of `bytes`: for embedding a PNG in an SVG overlay.
inline std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string enc;
  enc.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned v = (unsigned(bytes[i]) << 16) |
                       (i + 1 < bytes.size() ? unsigned(bytes[i + 1]) << 8 : 0u) |
                       (i + 2 < bytes.size() ? unsigned(bytes[i + 2]) : 0u);
    enc += digits[(v >> 18) & 63];
    enc += digits[(v >> 12) & 63];
    enc += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
    enc += i + 2 < bytes.size() ? digits[v & 63] : '=';
  }
  return enc;
}

/// True when `path` ends in ".svg": overlays are then written as SVG, else as PNG.
inline bool is_svg_path(const std::string& path) {
  return path.size() > 4 && path.compare(path.size() - 4, 4, ".svg") == 0;
}

}  // namespace doorgeom::tool
