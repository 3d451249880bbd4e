// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Drawing on an interleaved 8-bit RGB canvas for the tools' overlay pictures.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <doorgeom/core/types.hpp>

namespace doorgeom::tool {

struct rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

/// A 5 x 7 bitmap font for labels on PNG overlays: digits, capital letters (lower case is drawn
/// in capitals), a few signs; any other character draws as '?'. Row r of a glyph is bits 4..0,
/// left to right.
struct glyph_font {
  static constexpr int width = 5, height = 7, advance = 6;
  static constexpr const char* chars = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ.,:-/()%+=_'? ";
  static const std::uint8_t* rows(char ch) {
    static constexpr std::uint8_t table[][7] = {
        {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E},  // '0'
        {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E},  // '1'
        {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F},  // '2'
        {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E},  // '3'
        {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02},  // '4'
        {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E},  // '5'
        {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E},  // '6'
        {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08},  // '7'
        {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E},  // '8'
        {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C},  // '9'
        {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11},  // 'A'
        {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E},  // 'B'
        {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E},  // 'C'
        {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C},  // 'D'
        {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F},  // 'E'
        {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10},  // 'F'
        {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F},  // 'G'
        {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11},  // 'H'
        {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E},  // 'I'
        {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C},  // 'J'
        {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11},  // 'K'
        {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F},  // 'L'
        {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11},  // 'M'
        {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11},  // 'N'
        {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E},  // 'O'
        {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10},  // 'P'
        {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D},  // 'Q'
        {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11},  // 'R'
        {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E},  // 'S'
        {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04},  // 'T'
        {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E},  // 'U'
        {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04},  // 'V'
        {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A},  // 'W'
        {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11},  // 'X'
        {0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04},  // 'Y'
        {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F},  // 'Z'
        {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C},  // '.'
        {0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08},  // ','
        {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00},  // ':'
        {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00},  // '-'
        {0x01, 0x02, 0x02, 0x04, 0x08, 0x08, 0x10},  // '/'
        {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02},  // '('
        {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08},  // ')'
        {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03},  // '%'
        {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00},  // '+'
        {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00},  // '='
        {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F},  // '_'
        {0x04, 0x04, 0x08, 0x00, 0x00, 0x00, 0x00},  // "'"
        {0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04},  // '?'
        {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00},  // ' '
    };
    if (ch >= 'a' && ch <= 'z') ch = static_cast<char>(ch - 'a' + 'A');
    const char* hit = std::strchr(chars, ch);
    if (!hit || ch == '\0') hit = std::strchr(chars, '?');
    return table[hit - chars];
  }
};

/// Width in pixels of `text` drawn at `scale`.
inline int text_width(const std::string& text, int scale) {
  return text.empty() ? 0 : (static_cast<int>(text.size()) * glyph_font::advance - 1) * scale;
}

/// The label scale for a picture: 1 up to 400 rows, 2 up to 800, ... (readable at any size).
inline int text_scale(int height) {
  return std::max(1, std::min(8, height / 400 + 1));
}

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
  /// `text` with its top-left corner at (x, y), each font pixel a scale x scale square.
  void text(int x, int y, const std::string& str, rgb c, int scale = 1) {
    for (std::size_t k = 0; k < str.size(); ++k) {
      const std::uint8_t* g = glyph_font::rows(str[k]);
      const int gx = x + static_cast<int>(k) * glyph_font::advance * scale;
      for (int r = 0; r < glyph_font::height; ++r)
        for (int b = 0; b < glyph_font::width; ++b)
          if (g[r] & (0x10 >> b))
            for (int dy = 0; dy < scale; ++dy)
              for (int dx = 0; dx < scale; ++dx) put(gx + b * scale + dx, y + r * scale + dy, c);
    }
  }
  /// Darkens the pixels of [x0, x1) x [y0, y1) to `keep` of their value (a label background).
  void shade(int x0, int y0, int x1, int y1, double keep) {
    for (int y = std::max(0, y0); y < std::min(height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(width, x1); ++x)
        for (int k = 0; k < 3; ++k) {
          std::uint8_t& p = pixels[3 * (std::size_t(y) * width + x) + k];
          p = static_cast<std::uint8_t>(p * keep);
        }
  }
  /// A label: `str` on a shaded box whose top-left corner is (x, y), kept inside the canvas.
  void label(int x, int y, const std::string& str, rgb c, int scale) {
    const int pad = scale, w = text_width(str, scale) + 2 * pad,
              h = glyph_font::height * scale + 2 * pad;
    x = std::max(0, std::min(x, width - w));
    y = std::max(0, std::min(y, height - h));
    shade(x, y, x + w, y + h, 0.35);
    text(x + pad, y + pad, str, c, scale);
  }
  /// A legend in the top-left corner: per entry a swatch of its colour and its text.
  void legend(const std::vector<std::pair<rgb, std::string>>& entries, int scale) {
    if (entries.empty()) return;
    const int line_h = (glyph_font::height + 4) * scale, swatch = 4 * glyph_font::advance * scale;
    int w = 0;
    for (const auto& e : entries) w = std::max(w, text_width(e.second, scale));
    const int x0 = 4 * scale, y0 = 4 * scale;
    shade(x0, y0, x0 + swatch + w + 8 * scale,
          y0 + line_h * static_cast<int>(entries.size()) + 4 * scale, 0.3);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const int y = y0 + 4 * scale + static_cast<int>(k) * line_h;
      const double ym = y + glyph_font::height * scale / 2.0;
      line(x0 + 2 * scale, ym, x0 + swatch - 2 * scale, ym, entries[k].first, 2 * scale + 1);
      text(x0 + swatch + 2 * scale, y, entries[k].second, {255, 255, 255}, scale);
    }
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
