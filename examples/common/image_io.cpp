// SPDX-License-Identifier: BSD-3-Clause
#include "image_io.hpp"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include <sys/stat.h>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_FAILURE_USERMSG
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb_image.h>
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace doorgeom::tool {

namespace {
// stbi_failure_reason() is NULL when a decoder fails without setting one (e.g. a deflate block
// of the reserved type 3): never build a std::string from it directly.
std::string failure_reason() {
  const char* r = stbi_failure_reason();
  return r && *r ? r : "corrupt or unsupported file";
}
bool read_file(const std::string& path, std::size_t size, std::vector<unsigned char>& out) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  out.resize(size);
  const bool ok = std::fread(out.data(), 1, size, f) == size;
  std::fclose(f);
  return ok;
}

// stb's PNG reader grows its IDAT buffer to the length a chunk declares before reading it: a
// 100-byte file declaring a 1.7 GB chunk would allocate 1.7 GB. Every chunk of a PNG must lie
// inside the file (length + type + CRC), so the buffers can never exceed the file's size.
bool png_chunks_fit(const std::vector<unsigned char>& b) {
  static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (b.size() < 8 || std::memcmp(b.data(), sig, 8) != 0) return true;  // not a PNG
  std::size_t pos = 8;
  while (pos + 12 <= b.size()) {
    const std::size_t len = (std::size_t(b[pos]) << 24) | (std::size_t(b[pos + 1]) << 16) |
                            (std::size_t(b[pos + 2]) << 8) | std::size_t(b[pos + 3]);
    if (len > b.size() - pos - 12) return false;
    if (std::memcmp(b.data() + pos + 4, "IEND", 4) == 0) return true;
    pos += 12 + len;
  }
  return pos == b.size();  // a truncated chunk header is corrupt; stb reports a missing IEND
}

// stb_image reads the numbers of a binary PGM / PPM header (P5, P6) into an int without an
// overflow check: a width of ten or more digits is signed overflow inside stb. The header is
// scanned here first, the way stb scans it (whitespace, '#' comments to the end of the line),
// and a number that could overflow is rejected.
bool pnm_numbers_fit(const std::vector<unsigned char>& b) {
  if (b.size() < 2 || b[0] != 'P' || (b[1] != '5' && b[1] != '6')) return true;
  const auto space = [](unsigned char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
  };
  std::size_t pos = 2;
  for (int k = 0; k < 3; ++k) {  // width, height, maximum value
    for (;;) {
      while (pos < b.size() && space(b[pos])) ++pos;
      if (pos >= b.size() || b[pos] != '#') break;
      while (pos < b.size() && b[pos] != '\n' && b[pos] != '\r') ++pos;
    }
    long long v = 0;
    for (; pos < b.size() && b[pos] >= '0' && b[pos] <= '9'; ++pos) {
      if (v > (std::numeric_limits<int>::max() - 9) / 10) return false;
      v = v * 10 + (b[pos] - '0');
    }
  }
  return true;
}
}  // namespace

bool read_image(const std::string& path, loaded_image& out, std::string& error,
                std::size_t max_pixels) {
  out = loaded_image{};
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    error = path + ": cannot read image (" + std::strerror(errno) + ")";
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    error = path + ": is a directory, not an image";
    return false;
  }
  // The whole file in memory (its own size justifies the allocation), then every check on it.
  std::vector<unsigned char> bytes;
  if (!read_file(path, static_cast<std::size_t>(st.st_size), bytes)) {
    error = path + ": cannot read image (" + std::strerror(errno) + ")";
    return false;
  }
  if (!png_chunks_fit(bytes)) {
    error = path + ": cannot read image (corrupt PNG: a chunk runs past the end of the file)";
    return false;
  }
  if (!pnm_numbers_fit(bytes)) {
    error = path + ": cannot read image (corrupt PGM / PPM: a header number is too large)";
    return false;
  }
  const auto* data = bytes.data();
  const int len = static_cast<int>(bytes.size());
  // The declared size, from the header alone, against the limits before anything is decoded.
  int w = 0, h = 0, c = 0;
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
      !stbi_info_from_memory(data, len, &w, &h, &c)) {
    error = path + ": cannot read image (" + failure_reason() + ")";
    return false;
  }
  if (w <= 0 || h <= 0 || w > max_image_side || h > max_image_side ||
      static_cast<std::size_t>(w) > max_pixels / static_cast<std::size_t>(h)) {
    error = path + ": " + std::to_string(w) + "x" + std::to_string(h) +
            " image exceeds the limits (at most " + std::to_string(max_pixels) +
            " pixels, --max-pixels; at most " + std::to_string(max_image_side) + " per side)";
    return false;
  }
  if (stbi_is_16_bit_from_memory(data, len)) {
    stbi_us* p = stbi_load_16_from_memory(data, len, &w, &h, &c, 0);
    if (!p) {
      error = path + ": cannot read image (" + failure_reason() + ")";
      return false;
    }
    out.data16.assign(p, p + static_cast<std::size_t>(w) * h * c);
    stbi_image_free(p);
    out.bit_depth = 16;
  } else {
    stbi_uc* p = stbi_load_from_memory(data, len, &w, &h, &c, 0);
    if (!p) {
      error = path + ": cannot read image (" + failure_reason() + ")";
      return false;
    }
    out.data8.assign(p, p + static_cast<std::size_t>(w) * h * c);
    stbi_image_free(p);
  }
  out.width = w;
  out.height = h;
  out.channels = c;
  return true;
}

namespace {
int sample(const loaded_image& in, std::size_t i) {
  return in.bit_depth == 16 ? in.data16[i] >> 8 : in.data8[i];
}
}  // namespace

doorgeom::image<std::uint8_t> to_gray8(const loaded_image& in) {
  doorgeom::image<std::uint8_t> g(in.width, in.height);
  const std::size_t n = static_cast<std::size_t>(in.width) * in.height;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t b = i * static_cast<std::size_t>(in.channels);
    int v;
    if (in.channels >= 3)
      v = (299 * sample(in, b) + 587 * sample(in, b + 1) + 114 * sample(in, b + 2) + 500) / 1000;
    else
      v = sample(in, b);
    g.data()[i] = static_cast<std::uint8_t>(v);
  }
  return g;
}

std::vector<std::uint8_t> to_rgb8(const loaded_image& in) {
  const std::size_t n = static_cast<std::size_t>(in.width) * in.height;
  std::vector<std::uint8_t> rgb(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t b = i * static_cast<std::size_t>(in.channels);
    for (int k = 0; k < 3; ++k)
      rgb[3 * i + k] = static_cast<std::uint8_t>(sample(in, in.channels >= 3 ? b + k : b));
  }
  return rgb;
}

namespace {
// stb's file writer ignores fwrite errors: encode into memory, then write with every write and
// the close checked.
bool write_bytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  if (bytes.empty()) return false;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool wrote = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const bool flushed = std::fflush(f) == 0;
  const bool closed = std::fclose(f) == 0;
  return wrote && flushed && closed;
}
void append_to_vector(void* ctx, void* data, int size) {
  auto* v = static_cast<std::vector<unsigned char>*>(ctx);
  const auto* d = static_cast<const unsigned char*>(data);
  v->insert(v->end(), d, d + size);
}
}  // namespace

bool write_png_gray8(const std::string& path, doorgeom::image_view<const std::uint8_t> img) {
  std::vector<unsigned char> png;
  if (!stbi_write_png_to_func(append_to_vector, &png, img.width(), img.height(), 1, img.data(),
                              static_cast<int>(img.stride())))
    return false;
  return write_bytes(path, png);
}

bool write_png_rgb8(const std::string& path, int width, int height, const std::uint8_t* rgb) {
  return write_bytes(path, encode_png_rgb8(width, height, rgb));
}

std::vector<unsigned char> encode_png_rgb8(int width, int height, const std::uint8_t* rgb) {
  std::vector<unsigned char> out;
  if (!stbi_write_png_to_func(append_to_vector, &out, width, height, 3, rgb, 3 * width))
    out.clear();
  return out;
}

namespace {
std::uint32_t crc32(const unsigned char* p, std::size_t n, std::uint32_t crc = 0xFFFFFFFFu) {
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= p[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc;
}
void put32(std::vector<unsigned char>& v, std::uint32_t x) {
  for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<unsigned char>(x >> s));
}
void chunk(std::vector<unsigned char>& out, const char* type,
           const std::vector<unsigned char>& data) {
  const std::size_t start = out.size();
  put32(out, static_cast<std::uint32_t>(data.size()));
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  put32(out, crc32(out.data() + start + 4, out.size() - start - 4) ^ 0xFFFFFFFFu);
}
}  // namespace

namespace {
int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

/// One scanline filtered with PNG filter `type` (0 none, 1 sub, 2 up, 3 average, 4 Paeth; bpp
/// bytes per pixel) into `out` (the filter byte first); returns the sum of the filtered bytes read
/// as signed values, the usual heuristic for choosing a filter.
long filter_row(int type, const unsigned char* row, const unsigned char* prev, std::size_t n,
                std::size_t bpp, unsigned char* out) {
  out[0] = static_cast<unsigned char>(type);
  long cost = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int a = i >= bpp ? row[i - bpp] : 0, b = prev ? prev[i] : 0;
    const int c = i >= bpp && prev ? prev[i - bpp] : 0;
    const int pred = type == 1   ? a
                     : type == 2 ? b
                     : type == 3 ? (a + b) / 2
                     : type == 4 ? paeth(a, b, c)
                                 : 0;
    const auto v = static_cast<unsigned char>(row[i] - pred);
    out[i + 1] = v;
    cost += v < 128 ? v : 256 - v;
  }
  return cost;
}
}  // namespace

std::vector<unsigned char> encode_png_gray16(doorgeom::image_view<const std::uint16_t> img) {
  const std::size_t w = static_cast<std::size_t>(img.width()),
                    h = static_cast<std::size_t>(img.height()), n = 2 * w;
  if (w == 0 || h == 0 || (n + 1) * h > static_cast<std::size_t>(INT32_MAX / 2)) return {};
  // Scanlines of big-endian samples, each filtered by the filter with the smallest cost.
  std::vector<unsigned char> row(n), prev(n), trial(n + 1), best(n + 1), filtered;
  filtered.reserve((n + 1) * h);
  for (std::size_t y = 0; y < h; ++y) {
    for (std::size_t x = 0; x < w; ++x) {
      const std::uint16_t v = img(static_cast<int>(x), static_cast<int>(y));
      row[2 * x] = static_cast<unsigned char>(v >> 8);
      row[2 * x + 1] = static_cast<unsigned char>(v & 0xFF);
    }
    long best_cost = -1;
    for (int type = 0; type < 5; ++type) {
      const long cost = filter_row(type, row.data(), y ? prev.data() : nullptr, n, 2, trial.data());
      if (best_cost < 0 || cost < best_cost) best_cost = cost, best.swap(trial);
    }
    filtered.insert(filtered.end(), best.begin(), best.end());
    row.swap(prev);
  }
  int zlen = 0;
  unsigned char* z = stbi_zlib_compress(filtered.data(), static_cast<int>(filtered.size()), &zlen,
                                        stbi_write_png_compression_level);
  if (!z) return {};
  std::vector<unsigned char> out{137, 80, 78, 71, 13, 10, 26, 10};
  std::vector<unsigned char> ihdr;
  put32(ihdr, static_cast<std::uint32_t>(w));
  put32(ihdr, static_cast<std::uint32_t>(h));
  ihdr.insert(ihdr.end(), {16, 0, 0, 0, 0});  // 16-bit gray, deflate, adaptive filter, no interlace
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", std::vector<unsigned char>(z, z + zlen));
  STBIW_FREE(z);
  chunk(out, "IEND", {});
  return out;
}

bool write_png_gray16(const std::string& path, doorgeom::image_view<const std::uint16_t> img) {
  return write_bytes(path, encode_png_gray16(img));
}

}  // namespace doorgeom::tool
