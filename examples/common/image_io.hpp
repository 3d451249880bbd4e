// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Image files for doorgeom's tools (never for the library, which stays I/O-free): PNG, JPEG,
// PGM/PPM, BMP and TGA in through stb_image (Debian's libstb-dev), 8-bit PNG out through
// stb_image_write, and 16-bit grayscale PNG out through a small encoder of our own on stb's zlib
// compressor (stb writes 8-bit PNG only).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <doorgeom/core/image_view.hpp>

#include "depth_io.hpp"  // default_max_pixels

namespace doorgeom::tool {

/// A decoded file: `channels` interleaved samples per pixel (1 gray, 2 gray+alpha, 3 RGB, 4 RGBA),
/// 8-bit samples in `data8` or 16-bit samples in `data16` (bit_depth says which).
struct loaded_image {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bit_depth = 8;
  std::vector<std::uint8_t> data8;
  std::vector<std::uint16_t> data16;
};

/// Longest side the tools decode (stb's own limit is 2^24; a 16777216 x 1 strip is no photo).
inline constexpr int max_image_side = 65535;

/// Read an image file; false with a one-line reason naming the file in `error` when it cannot be
/// read. The size declared in the header is checked against `max_pixels` and max_image_side
/// before anything is decoded (a 119-byte PGM may declare 30000 x 30000).
bool read_image(const std::string& path, loaded_image& out, std::string& error,
                std::size_t max_pixels = default_max_pixels);

/// Luminance (ITU-R BT.601 weights) as 8-bit gray; 16-bit inputs are scaled to 8 bits.
doorgeom::image<std::uint8_t> to_gray8(const loaded_image& in);

/// Interleaved 8-bit RGB (gray is replicated, alpha dropped).
std::vector<std::uint8_t> to_rgb8(const loaded_image& in);

bool write_png_gray8(const std::string& path, doorgeom::image_view<const std::uint8_t> img);
bool write_png_rgb8(const std::string& path, int width, int height, const std::uint8_t* rgb);
/// PNG-encode interleaved 8-bit RGB into memory (for embedding in SVG overlays).
std::vector<unsigned char> encode_png_rgb8(int width, int height, const std::uint8_t* rgb);
/// 16-bit grayscale PNG: big-endian samples, each row with the PNG filter of smallest cost (sum
/// of the filtered bytes as signed values), deflate-compressed (stb's zlib encoder at its PNG
/// level). Empty when the image is empty or over 1 GiB of samples.
std::vector<unsigned char> encode_png_gray16(doorgeom::image_view<const std::uint16_t> img);
bool write_png_gray16(const std::string& path, doorgeom::image_view<const std::uint16_t> img);

}  // namespace doorgeom::tool
