// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Writing point clouds as PCD files (the Point Cloud Library's format, version 0.7), ASCII or
/// binary, with x y z float fields and an optional packed rgb field; organized clouds keep their
/// WIDTH x HEIGHT. Dependency-free: std::ostream only. NaN points (missing measurements) are
/// written as they are, as PCL does for organized clouds ("nan" in ASCII files).
///
/// Format reference: the PCD file format description in the PCL documentation (header lines
/// VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA). The packed rgb
/// field is a 4-byte unsigned integer 0x00RRGGBB (TYPE U), which PCL reads into PointXYZRGB.
///
/// Output is byte-for-byte deterministic: ASCII numbers use the shortest round-trip decimal form
/// (std::to_chars where the standard library has it, else "%.9g" in the C locale), binary data
/// is little-endian IEEE-754 as on every platform PCL supports.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"

#if defined(__has_include)
#if __has_include(<charconv>)
#include <charconv>
#endif
#endif

namespace doorgeom {

enum class pcd_format { ascii, binary };

namespace detail {

inline void append_float(std::string& out, float v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buf[32];
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
#else
  const int n = std::snprintf(buf, sizeof(buf), "%.9g", static_cast<double>(v));
  out.append(buf, static_cast<std::size_t>(n > 0 ? n : 0));
#endif
}

inline void put_le32(std::string& out, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v & 0xFFu), static_cast<char>((v >> 8) & 0xFFu),
                     static_cast<char>((v >> 16) & 0xFFu), static_cast<char>((v >> 24) & 0xFFu)};
  out.append(b, 4);
}

inline std::uint32_t float_bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof(u));
  return u;
}

}  // namespace detail

/// The PCD file (header and data) of `cloud` as a string. `rgb`, when not null, holds 3 bytes per
/// point (R, G, B), e.g. a colour image registered to an organized cloud.
inline std::string pcd_string(const cloud_view& cloud, pcd_format format = pcd_format::binary,
                              const std::uint8_t* rgb = nullptr) {
  const std::size_t n = cloud.size();
  const std::size_t width = n == 0 ? 0 : cloud.width(), height = n == 0 ? 1 : cloud.height();
  std::string out;
  out += "# .PCD v0.7 - Point Cloud Data file format (doorgeom)\nVERSION 0.7\n";
  out += rgb ? "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
             : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  out += "WIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) + "\n";
  out += "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) + "\n";
  out += format == pcd_format::ascii ? "DATA ascii\n" : "DATA binary\n";
  if (format == pcd_format::ascii) {
    out.reserve(out.size() + n * (rgb ? 40 : 30));
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        if (k) out += ' ';
        detail::append_float(out, cloud.coord(i, k));
      }
      if (rgb) {
        const std::uint32_t packed = (std::uint32_t(rgb[3 * i]) << 16) |
                                     (std::uint32_t(rgb[3 * i + 1]) << 8) |
                                     std::uint32_t(rgb[3 * i + 2]);
        out += ' ';
        out += std::to_string(packed);
      }
      out += '\n';
    }
  } else {
    out.reserve(out.size() + n * (rgb ? 16 : 12));
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) detail::put_le32(out, detail::float_bits(cloud.coord(i, k)));
      if (rgb)
        detail::put_le32(out, (std::uint32_t(rgb[3 * i]) << 16) |
                                  (std::uint32_t(rgb[3 * i + 1]) << 8) |
                                  std::uint32_t(rgb[3 * i + 2]));
    }
  }
  return out;
}

/// Write `cloud` to a stream in PCD format. Throws doorgeom::invalid_argument ("write_pcd: ...")
/// when the stream fails, as read_pcd does for a file it cannot read.
inline void write_pcd(std::ostream& os, const cloud_view& cloud,
                      pcd_format format = pcd_format::binary, const std::uint8_t* rgb = nullptr) {
  const std::string s = pcd_string(cloud, format, rgb);
  os.write(s.data(), static_cast<std::streamsize>(s.size()));
  DOORGEOM_CHECK(static_cast<bool>(os), "write_pcd: the stream failed");
}

/// Write `cloud` to the file `path`. Throws doorgeom::invalid_argument naming the file when it
/// cannot be written (open, every write, the flush and the close are checked: a full disk is an
/// error, not a short file). A failed call may leave a partial file; write to a temporary and
/// rename it for an atomic result.
inline void write_pcd(const std::string& path, const cloud_view& cloud,
                      pcd_format format = pcd_format::binary, const std::uint8_t* rgb = nullptr) {
  std::ofstream f(path, std::ios::binary);
  DOORGEOM_CHECK(static_cast<bool>(f), "write_pcd: " + path + ": cannot open for writing");
  const std::string s = pcd_string(cloud, format, rgb);
  f.write(s.data(), static_cast<std::streamsize>(s.size()));
  f.flush();
  f.close();
  DOORGEOM_CHECK(!f.fail(), "write_pcd: " + path + ": write failed");
}

}  // namespace doorgeom
