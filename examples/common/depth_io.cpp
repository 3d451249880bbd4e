// SPDX-License-Identifier: BSD-3-Clause
#include "depth_io.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "image_io.hpp"

namespace doorgeom::tool {

namespace {

bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  if (s.size() < n) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - n + i])) != suffix[i]) return false;
  return true;
}

// One whitespace-delimited header token of a PFM file (at most 32 characters).
bool pfm_token(const std::string& bytes, std::size_t& pos, std::string& tok) {
  while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
  tok.clear();
  while (pos < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[pos]))) {
    if (tok.size() >= 32) return false;
    tok += bytes[pos++];
  }
  return !tok.empty();
}

bool parse_dimension(const std::string& tok, std::size_t& v) {
  if (tok.empty() || tok.size() > 9) return false;  // at most 999 999 999
  v = 0;
  for (char c : tok) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<std::size_t>(c - '0');
  }
  return v > 0;
}

bool read_pfm(const std::string& path, image<float>& out, std::string& error,
              std::size_t max_pixels) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    error = path + ": cannot open depth file";
    return false;
  }
  std::ostringstream ss;
  ss << f.rdbuf();
  if (!f.good() && !f.eof()) {
    error = path + ": cannot read depth file";
    return false;
  }
  const std::string bytes = ss.str();
  std::size_t pos = 0;
  std::string magic, ws, hs, scale_s;
  if (!pfm_token(bytes, pos, magic) || (magic != "Pf" && magic != "PF")) {
    error = path + ": not a PFM file (expected \"Pf\")";
    return false;
  }
  if (magic == "PF") {
    error = path + ": PFM has 3 channels; depth must be one channel (\"Pf\")";
    return false;
  }
  std::size_t w = 0, h = 0;
  if (!pfm_token(bytes, pos, ws) || !pfm_token(bytes, pos, hs) || !parse_dimension(ws, w) ||
      !parse_dimension(hs, h) || !pfm_token(bytes, pos, scale_s)) {
    error = path + ": PFM header must give a positive width, height and scale";
    return false;
  }
  char* end = nullptr;
  const double scale = std::strtod(scale_s.c_str(), &end);
  if (end != scale_s.c_str() + scale_s.size() || !std::isfinite(scale) || scale == 0) {
    error = path + ": PFM scale must be a non-zero number";
    return false;
  }
  if (w > max_pixels / h) {
    error = path + ": " + std::to_string(w) + "x" + std::to_string(h) +
            " exceeds the pixel limit of " + std::to_string(max_pixels);
    return false;
  }
  if (w > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
      h > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    error = path + ": PFM dimensions too large";
    return false;
  }
  ++pos;  // exactly one whitespace byte ends the header
  const std::size_t need = 4 * w * h;
  if (pos > bytes.size() || bytes.size() - pos < need) {
    error = path + ": PFM declares " + std::to_string(w) + "x" + std::to_string(h) +
            " but holds fewer bytes";
    return false;
  }
  const bool little = scale < 0;
  out = image<float>(static_cast<int>(w), static_cast<int>(h));
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + pos);
  for (std::size_t row = 0; row < h; ++row) {
    const int y = static_cast<int>(h - 1 - row);
    for (std::size_t x = 0; x < w; ++x, p += 4) {
      const std::uint32_t u = little ? (std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 |
                                        std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24)
                                     : (std::uint32_t(p[3]) | std::uint32_t(p[2]) << 8 |
                                        std::uint32_t(p[1]) << 16 | std::uint32_t(p[0]) << 24);
      float v;
      std::memcpy(&v, &u, 4);
      out(static_cast<int>(x), y) = (std::isfinite(v) && v > 0) ? v : std::nanf("");
    }
  }
  return true;
}

}  // namespace

bool read_depth(const std::string& path, image<float>& out, std::string& error,
                std::size_t max_pixels) {
  if (ends_with(path, ".pfm")) return read_pfm(path, out, error, max_pixels);
  loaded_image li;
  if (!read_image(path, li, error, max_pixels)) return false;
  if (li.bit_depth != 16 || li.channels != 1) {
    error = path + ": a depth PNG must be 16-bit with one channel (millimetres)";
    return false;
  }
  if (static_cast<std::size_t>(li.width) > max_pixels / static_cast<std::size_t>(li.height)) {
    error = path + ": image exceeds the pixel limit of " + std::to_string(max_pixels);
    return false;
  }
  out = image<float>(li.width, li.height);
  for (int y = 0; y < li.height; ++y)
    for (int x = 0; x < li.width; ++x) {
      const std::uint16_t mm = li.data16[static_cast<std::size_t>(y) * li.width + x];
      out(x, y) = mm == 0 ? std::nanf("") : static_cast<float>(mm) * 0.001f;
    }
  return true;
}

std::string pfm_bytes(image_view<const float> img) {
  std::string out =
      "Pf\n" + std::to_string(img.width()) + " " + std::to_string(img.height()) + "\n-1.0\n";
  out.reserve(out.size() +
              4 * static_cast<std::size_t>(img.width()) * static_cast<std::size_t>(img.height()));
  for (int y = img.height() - 1; y >= 0; --y) {
    const float* row = img.row(y);
    for (int x = 0; x < img.width(); ++x) {
      std::uint32_t u;
      std::memcpy(&u, &row[x], 4);
      const char b[4] = {static_cast<char>(u & 0xFFu), static_cast<char>((u >> 8) & 0xFFu),
                         static_cast<char>((u >> 16) & 0xFFu),
                         static_cast<char>((u >> 24) & 0xFFu)};
      out.append(b, 4);
    }
  }
  return out;
}

}  // namespace doorgeom::tool
