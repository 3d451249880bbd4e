// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// A dependency-free reader for the PCD point-cloud format (versions 0.6 and 0.7), for the 3-D
/// door-leaf detector's inputs (door-leaf-detection-3d-sensor §II-B: the recordings are PCL
/// clouds).
///
/// Supported: `DATA ascii`, `DATA binary` (row-major records) and `DATA binary_compressed`
/// (a little-endian uint32 compressed size, a uint32 uncompressed size, then LZF-compressed data
/// laid out field by field: all points' first field, then all points' second field, ...). The
/// LZF decompressor is written here from the format's description (a control byte < 32 starts a
/// literal run of ctrl + 1 bytes; otherwise the top 3 bits are a length - 2 (7 = "read one more
/// length byte") and the low 5 bits plus the next byte an offset - 1 back into the output).
///
/// Only the x, y and z fields are read (any numeric type F/I/U of size 1, 2, 4 or 8, converted
/// to float); other fields (rgb, normals, padding `_`) are skipped. WIDTH x HEIGHT is kept: a
/// cloud with HEIGHT > 1 comes back organized. Malformed files throw doorgeom::invalid_argument
/// with a message that starts with "read_pcd:" (read_pcd adds the file name); the reader never
/// reads past the buffer and never allocates more than the file's own bytes justify (see
/// pcd_read_params for the limits).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"

namespace doorgeom {

/// The header of a PCD file.
struct pcd_header {
  std::string version;              ///< e.g. "0.7"
  std::vector<std::string> fields;  ///< field names in order
  std::vector<int> sizes;           ///< bytes per element of each field
  std::vector<char> types;          ///< 'F', 'I' or 'U' per field
  std::vector<int> counts;          ///< elements per field
  std::size_t width = 0;            ///< WIDTH
  std::size_t height = 1;           ///< HEIGHT (> 1: organized)
  std::size_t points = 0;           ///< POINTS (= width * height)
  std::string data;                 ///< "ascii", "binary" or "binary_compressed"
  std::size_t data_offset = 0;      ///< byte offset of the data section in the buffer
  /// Bytes of one point's record (sum of size * count).
  std::size_t record_size() const {
    std::size_t s = 0;
    for (std::size_t f = 0; f < sizes.size(); ++f)
      s += static_cast<std::size_t>(sizes[f]) * static_cast<std::size_t>(counts[f]);
    return s;
  }
};

namespace detail {

[[noreturn]] inline void pcd_fail(const std::string& what) {
  throw ::doorgeom::invalid_argument("read_pcd: " + what);
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
// GCC 12 warns about the bounds-checked copies below when inlined into small fixed buffers.
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#endif
/// LZF decompression of `in_len` bytes into `out` (capacity `out_len`). Returns the number of
/// bytes written, or SIZE_MAX when the stream is malformed or does not fit.
inline std::size_t lzf_decompress(const unsigned char* in, std::size_t in_len, unsigned char* out,
                                  std::size_t out_len) noexcept {
  constexpr std::size_t bad = std::numeric_limits<std::size_t>::max();
  std::size_t ip = 0, op = 0;
  while (ip < in_len) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32u) {  // literal run
      const std::size_t len = ctrl + 1u;
      if (ip + len > in_len || op + len > out_len) return bad;
      std::memcpy(out + op, in + ip, len);
      ip += len;
      op += len;
    } else {  // back reference
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= in_len) return bad;
        len += in[ip++];
      }
      if (ip >= in_len) return bad;
      const std::size_t back = ((static_cast<std::size_t>(ctrl & 0x1fu) << 8) | in[ip++]) + 1u;
      len += 2;
      if (back > op || op + len > out_len) return bad;
      unsigned char* dst = out + op;
      const unsigned char* src = dst - back;
      if (back >= len) {
        std::memcpy(dst, src, len);
      } else {
        for (std::size_t k = 0; k < len; ++k) dst[k] = src[k];  // overlapping: repeats a pattern
      }
      op += len;
    }
  }
  return op;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

inline double pcd_load_value(const unsigned char* p, char type, int size) noexcept {
  switch (type) {
    case 'F':
      if (size == 4) {
        float v;
        std::memcpy(&v, p, 4);
        return v;
      }
      if (size == 8) {
        double v;
        std::memcpy(&v, p, 8);
        return v;
      }
      break;
    case 'I':
      if (size == 1) {
        std::int8_t v;
        std::memcpy(&v, p, 1);
        return v;
      }
      if (size == 2) {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return v;
      }
      if (size == 4) {
        std::int32_t v;
        std::memcpy(&v, p, 4);
        return v;
      }
      if (size == 8) {
        std::int64_t v;
        std::memcpy(&v, p, 8);
        return static_cast<double>(v);
      }
      break;
    case 'U':
      if (size == 1) {
        std::uint8_t v;
        std::memcpy(&v, p, 1);
        return v;
      }
      if (size == 2) {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
      }
      if (size == 4) {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
      }
      if (size == 8) {
        std::uint64_t v;
        std::memcpy(&v, p, 8);
        return static_cast<double>(v);
      }
      break;
    default:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace detail

/// Limits of the PCD reader: a file whose header declares more is rejected before anything is
/// allocated. The data section is also checked against the bytes actually present (binary:
/// POINTS x record size; ascii: at least two bytes per value; binary_compressed: the compressed
/// size against the file and the uncompressed size against POINTS and LZF's largest expansion).
struct pcd_read_params {
  std::size_t max_points = 100'000'000;  ///< largest POINTS accepted (1.2 GB of float xyz)
  std::size_t max_file_bytes = std::size_t(4) << 30;  ///< largest file read_pcd reads (4 GiB)
  void validate() const {
    DOORGEOM_CHECK(max_points >= 1, "pcd_read_params.max_points must be >= 1");
    DOORGEOM_CHECK(max_file_bytes >= 1, "pcd_read_params.max_file_bytes must be >= 1");
  }
};

namespace detail {

/// Splits a header line into whitespace-separated tokens.
inline std::vector<std::string> pcd_tokens(const std::string& line) {
  std::vector<std::string> t;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > b) t.push_back(line.substr(b, i - b));
  }
  return t;
}

/// A non-negative decimal integer written with digits only (no sign, no suffix), <= max.
inline std::size_t pcd_unsigned(const std::string& key, const std::string& tok,
                                std::size_t max = std::numeric_limits<std::size_t>::max()) {
  if (tok.empty()) pcd_fail(key + " must be a non-negative integer");
  std::size_t v = 0;
  for (const char c : tok) {
    if (c < '0' || c > '9')
      pcd_fail(key + " must be a non-negative integer, not '" + tok.substr(0, 40) + "'");
    const auto d = static_cast<std::size_t>(c - '0');
    if (v > (max - d) / 10) pcd_fail(key + " " + tok.substr(0, 40) + " is too large");
    v = v * 10 + d;
  }
  return v;
}

/// A number of the ascii data section: the whole token must be a number ("nan" and "inf" as PCL
/// writes them are numbers).
inline double pcd_number(const char* b, const char* e) {
  std::string token(b, static_cast<std::size_t>(e - b));
  char* stop = nullptr;
  const double d = std::strtod(token.c_str(), &stop);
  if (token.empty() || stop != token.c_str() + token.size())
    pcd_fail("bad ascii value '" + token.substr(0, 40) + "'");
  return d;
}

}  // namespace detail

/// Parse the header of a PCD buffer (up to and including the DATA line). Strict: every header
/// number is a decimal integer token, TYPE is F, I or U with a SIZE that type has (F: 4 or 8;
/// I, U: 1, 2, 4 or 8), COUNT >= 1, WIDTH x HEIGHT = POINTS without overflow, POINTS <=
/// params.max_points.
inline pcd_header parse_pcd_header(const void* data, std::size_t size,
                                   const pcd_read_params& params = {}) {
  params.validate();
  const char* s = static_cast<const char*>(data);
  pcd_header h;
  std::size_t pos = 0;
  bool have_points = false, have_width = false, have_height = false, have_count = false,
       have_type = false;
  constexpr std::size_t max_fields = 4096, max_count = std::size_t(1) << 20;
  while (pos < size) {
    std::size_t end = pos;
    while (end < size && s[end] != '\n') ++end;
    std::string line(s + pos, end - pos);
    pos = end < size ? end + 1 : end;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const auto tok = detail::pcd_tokens(line);
    if (tok.empty()) continue;
    const std::string& key = tok[0];
    const std::size_t nv = tok.size() - 1;
    auto one = [&]() -> const std::string& {
      if (nv != 1) detail::pcd_fail(key + " needs exactly one value");
      return tok[1];
    };
    if (nv > max_fields) detail::pcd_fail(key + " has more than 4096 values");
    if (key == "VERSION") {
      h.version = one();
    } else if (key == "FIELDS" || key == "COLUMNS") {
      h.fields.assign(tok.begin() + 1, tok.end());
    } else if (key == "SIZE") {
      h.sizes.clear();
      for (std::size_t k = 1; k < tok.size(); ++k)
        h.sizes.push_back(static_cast<int>(detail::pcd_unsigned("SIZE", tok[k], 8)));
    } else if (key == "TYPE") {
      h.types.clear();
      for (std::size_t k = 1; k < tok.size(); ++k) {
        if (tok[k] != "F" && tok[k] != "I" && tok[k] != "U")
          detail::pcd_fail("TYPE must be F, I or U, not '" + tok[k].substr(0, 20) + "'");
        h.types.push_back(tok[k][0]);
      }
      have_type = true;
    } else if (key == "COUNT") {
      h.counts.clear();
      for (std::size_t k = 1; k < tok.size(); ++k)
        h.counts.push_back(static_cast<int>(detail::pcd_unsigned("COUNT", tok[k], max_count)));
      have_count = true;
    } else if (key == "WIDTH") {
      h.width = detail::pcd_unsigned("WIDTH", one());
      have_width = true;
    } else if (key == "HEIGHT") {
      h.height = detail::pcd_unsigned("HEIGHT", one());
      have_height = true;
    } else if (key == "POINTS") {
      h.points = detail::pcd_unsigned("POINTS", one());
      have_points = true;
    } else if (key == "VIEWPOINT") {
      // The sensor pose is not used: points are returned in the file's frame.
      if (nv != 7) detail::pcd_fail("VIEWPOINT needs 7 values");
    } else if (key == "DATA") {
      h.data = one();
      h.data_offset = pos;
      break;
    } else {
      detail::pcd_fail("unknown header line '" + line.substr(0, 40) + "'");
    }
  }
  if (h.data.empty()) detail::pcd_fail("no DATA line (not a PCD file?)");
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed")
    detail::pcd_fail("unsupported DATA '" + h.data.substr(0, 40) + "'");
  if (h.fields.empty()) detail::pcd_fail("no FIELDS");
  if (h.sizes.size() != h.fields.size()) detail::pcd_fail("SIZE does not match FIELDS");
  if (!have_type) h.types.assign(h.fields.size(), 'F');
  if (!have_count) h.counts.assign(h.fields.size(), 1);
  if (h.types.size() != h.fields.size()) detail::pcd_fail("TYPE does not match FIELDS");
  if (h.counts.size() != h.fields.size()) detail::pcd_fail("COUNT does not match FIELDS");
  for (std::size_t f = 0; f < h.fields.size(); ++f) {
    const int sz = h.sizes[f];
    if (h.types[f] == 'F' ? sz != 4 && sz != 8 : sz != 1 && sz != 2 && sz != 4 && sz != 8)
      detail::pcd_fail(std::string("field '") + h.fields[f].substr(0, 40) + "': SIZE " +
                       std::to_string(sz) + " is not a size of TYPE " + h.types[f] +
                       (h.types[f] == 'F' ? " (4 or 8)" : " (1, 2, 4 or 8)"));
    if (h.counts[f] < 1) detail::pcd_fail("field count must be >= 1");
  }
  if (!have_height) h.height = 1;
  if (!have_width) h.width = h.points;
  if (h.height == 0) detail::pcd_fail("HEIGHT must be >= 1");
  if (h.width > std::numeric_limits<std::size_t>::max() / h.height)
    detail::pcd_fail("WIDTH * HEIGHT overflows");
  if (!have_points) h.points = h.width * h.height;
  if (h.width * h.height != h.points) detail::pcd_fail("WIDTH * HEIGHT must equal POINTS");
  if (h.points > params.max_points)
    detail::pcd_fail("POINTS " + std::to_string(h.points) + " exceeds the limit of " +
                     std::to_string(params.max_points) + " (pcd_read_params.max_points)");
  return h;
}

/// Read the x, y, z coordinates of a PCD file held in memory (see the file comment for the
/// supported layouts). A cloud with HEIGHT > 1 is organized (width x height, NaN kept).
[[nodiscard]] inline point_cloud parse_pcd(const void* data, std::size_t size,
                                           const pcd_read_params& params = {}) {
  const pcd_header h = parse_pcd_header(data, size, params);
  const auto* bytes = static_cast<const unsigned char*>(data);
  int fx = -1, fy = -1, fz = -1;
  std::vector<std::size_t> field_offset(h.fields.size());
  std::size_t off = 0;
  for (std::size_t f = 0; f < h.fields.size(); ++f) {
    if (h.fields[f] == "x") fx = static_cast<int>(f);
    if (h.fields[f] == "y") fy = static_cast<int>(f);
    if (h.fields[f] == "z") fz = static_cast<int>(f);
    field_offset[f] = off;
    off += static_cast<std::size_t>(h.sizes[f]) * static_cast<std::size_t>(h.counts[f]);
  }
  if (fx < 0 || fy < 0 || fz < 0) detail::pcd_fail("the fields x, y and z are required");
  const int xyz[3] = {fx, fy, fz};
  const std::size_t n = h.points;
  const std::size_t rec = h.record_size();  // <= 4096 fields x 8 bytes x 2^20: no overflow
  const unsigned char* body = bytes + h.data_offset;
  const std::size_t body_size = size - h.data_offset;

  // Sizes against the bytes present, before anything is allocated.
  std::size_t columns = 0;
  for (std::size_t f = 0; f < h.fields.size(); ++f)
    columns += static_cast<std::size_t>(h.counts[f]);
  std::uint32_t csize = 0, usize = 0;
  if (h.data == "ascii") {
    // Every value takes at least one character and one separator (the last one may lack it).
    if (n > 0 && n > ((body_size + 1) / 2) / columns)
      detail::pcd_fail("ascii data ends early (POINTS " + std::to_string(n) + " need at least " +
                       std::to_string(n) + " x " + std::to_string(columns) + " values)");
  } else if (h.data == "binary") {
    if (n > body_size / rec)
      detail::pcd_fail("binary data ends early (POINTS " + std::to_string(n) + " x " +
                       std::to_string(rec) + " bytes > " + std::to_string(body_size) + ")");
  } else {
    if (body_size < 8) detail::pcd_fail("binary_compressed data ends early");
    std::memcpy(&csize, body, 4);
    std::memcpy(&usize, body + 4, 4);
    if (csize > body_size - 8)
      detail::pcd_fail("binary_compressed: compressed size exceeds the file");
    if (n > std::numeric_limits<std::size_t>::max() / rec ||
        static_cast<std::size_t>(usize) != n * rec)
      detail::pcd_fail("binary_compressed: uncompressed size does not match POINTS");
    // One LZF token of 3 bytes yields at most 264 bytes: nothing larger can be in the stream.
    if (static_cast<std::size_t>(usize) > 88 * static_cast<std::size_t>(csize))
      detail::pcd_fail(
          "binary_compressed: uncompressed size exceeds what the compressed size holds");
  }

  point_cloud cloud;
  cloud.points.resize(n);
  cloud.width = h.height > 1 ? h.width : 0;
  cloud.height = h.height > 1 ? h.height : 1;
  const float nan = std::numeric_limits<float>::quiet_NaN();

  if (h.data == "ascii") {
    // Values of one point are whitespace separated; points are usually one per line, but any
    // whitespace is accepted. Column of each xyz value within a record:
    std::size_t col[3] = {0, 0, 0};
    std::size_t c0 = 0;
    for (std::size_t f = 0; f < h.fields.size(); ++f) {
      for (int k = 0; k < 3; ++k)
        if (static_cast<int>(f) == xyz[k]) col[k] = c0;
      c0 += static_cast<std::size_t>(h.counts[f]);
    }
    const char* p = reinterpret_cast<const char*>(body);
    const char* end = reinterpret_cast<const char*>(bytes) + size;
    for (std::size_t i = 0; i < n; ++i) {
      float v[3] = {nan, nan, nan};
      for (std::size_t c = 0; c < columns; ++c) {
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
        if (p >= end) detail::pcd_fail("ascii data ends early (point " + std::to_string(i) + ")");
        const char* t = p;
        while (p < end && !(*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
        const double d = detail::pcd_number(t, p);  // every value must be a number
        for (int k = 0; k < 3; ++k)
          if (c == col[k]) v[k] = static_cast<float>(d);
      }
      cloud.points[i] = Eigen::Vector3f(v[0], v[1], v[2]);
    }
    return cloud;
  }

  if (h.data == "binary") {
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned char* r = body + i * rec;
      float v[3];
      for (int k = 0; k < 3; ++k) {
        const auto f = static_cast<std::size_t>(xyz[k]);
        v[k] =
            static_cast<float>(detail::pcd_load_value(r + field_offset[f], h.types[f], h.sizes[f]));
      }
      cloud.points[i] = Eigen::Vector3f(v[0], v[1], v[2]);
    }
    return cloud;
  }

  // binary_compressed
  std::vector<unsigned char> raw(usize);
  if (usize > 0) {
    const std::size_t got = detail::lzf_decompress(body + 8, csize, raw.data(), raw.size());
    if (got != usize) detail::pcd_fail("binary_compressed: corrupt LZF data");
  }
  for (std::size_t i = 0; i < n; ++i) {
    float v[3];
    for (int k = 0; k < 3; ++k) {
      const auto f = static_cast<std::size_t>(xyz[k]);
      const std::size_t elem =
          static_cast<std::size_t>(h.sizes[f]) * static_cast<std::size_t>(h.counts[f]);
      // Field-major layout: field f's block starts at n * (offset of f within a record).
      const unsigned char* p = raw.data() + n * field_offset[f] + i * elem;
      v[k] = static_cast<float>(detail::pcd_load_value(p, h.types[f], h.sizes[f]));
    }
    cloud.points[i] = Eigen::Vector3f(v[0], v[1], v[2]);
  }
  return cloud;
}

/// Read the x, y, z coordinates of the PCD file at `path` (see parse_pcd). Errors name the file:
/// "read_pcd: PATH: reason". A directory, a file that cannot be opened or read, or one larger
/// than params.max_file_bytes is an error.
[[nodiscard]] inline point_cloud read_pcd(const std::string& path,
                                          const pcd_read_params& params = {}) {
  params.validate();
  const auto fail = [&](const std::string& why) { detail::pcd_fail(path + ": " + why); };
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) fail("cannot open (no such file)");
  if (std::filesystem::is_directory(st)) fail("is a directory, not a PCD file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot open");
  std::vector<char> buf;
  if (std::filesystem::is_regular_file(st)) {
    const auto bytes = std::filesystem::file_size(path, ec);
    if (ec) fail("cannot read its size");
    if (bytes > params.max_file_bytes)
      fail("file of " + std::to_string(bytes) + " bytes exceeds the limit of " +
           std::to_string(params.max_file_bytes) + " (pcd_read_params.max_file_bytes)");
    buf.resize(static_cast<std::size_t>(bytes));
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    if (static_cast<std::size_t>(in.gcount()) != buf.size()) fail("cannot read (file changed?)");
  } else {  // a pipe or device: read in chunks up to the limit
    char chunk[65536];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
      buf.insert(buf.end(), chunk, chunk + in.gcount());
      if (buf.size() > params.max_file_bytes)
        fail("input exceeds the limit of " + std::to_string(params.max_file_bytes) +
             " bytes (pcd_read_params.max_file_bytes)");
    }
    if (in.bad()) fail("read error");
  }
  try {
    return parse_pcd(buf.data(), buf.size(), params);
  } catch (const ::doorgeom::invalid_argument& e) {
    const std::string what = e.what();
    const auto at = what.find("read_pcd: ");  // after DOORGEOM_CHECK's "doorgeom: " prefix
    detail::pcd_fail(path + ": " + (at == std::string::npos ? what : what.substr(at + 10)));
  }
}

}  // namespace doorgeom
