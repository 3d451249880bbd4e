// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// JSON for the tools (parameter files, ground truth, results) through nlohmann-json: a strict
// RFC 8259 reader (no NaN, infinities or hex numbers; bad \u escapes are errors) that names the
// file in every error, checked conversions of JSON numbers to the integers and floats the tools
// use, and output helpers (non-finite numbers as null, values rounded to the digits the tools
// print). Not for the library, which does no I/O.

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sys/stat.h>

#include <nlohmann/json.hpp>

namespace doorgeom::tool {

/// Objects keep their keys in insertion order (the order the tools write them).
using json = nlohmann::ordered_json;

/// A malformed or unreadable JSON input (exit status 2; the message names the file).
struct json_error : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// The text of `path`; throws json_error for a missing file, a directory or a read error.
inline std::string read_text_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw json_error(path + ": cannot read (" + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) throw json_error(path + ": is a directory, not a file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw json_error(path + ": cannot read");
  std::stringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw json_error(path + ": read error");
  return ss.str();
}

/// Parses `text` strictly; `where` (a file name) starts every error message.
inline json parse_json(const std::string& text, const std::string& where) {
  try {
    return json::parse(text);  // RFC 8259: NaN, Infinity, hex and bad escapes are parse errors
  } catch (const json::exception& e) {
    throw json_error(where + ": invalid JSON: " + e.what());
  }
}

inline json read_json_file(const std::string& path) {
  return parse_json(read_text_file(path), path);
}

/// `v` as a double; throws json_error("WHERE must be a number") otherwise.
inline double to_number(const json& v, const std::string& where) {
  if (!v.is_number()) throw json_error(where + " must be a number");
  return v.get<double>();
}

/// `v` as a double in [lo, hi].
inline double to_number_in(const json& v, const std::string& where, double lo, double hi) {
  const double d = to_number(v, where);
  if (!(d >= lo && d <= hi))
    throw json_error(where + " must be in [" + json(lo).dump() + ", " + json(hi).dump() + "]");
  return d;
}

/// `v` as a float: a number within the float range (a larger double would make the conversion
/// undefined).
inline float to_float(const json& v, const std::string& where) {
  const double lim = static_cast<double>(std::numeric_limits<float>::max());
  return static_cast<float>(to_number_in(v, where, -lim, lim));
}

/// `v` as an integer in [lo, hi]: a JSON integer, or a number with no fractional part (2.0);
/// 2.5, 1e300 and strings are errors naming `where`.
inline long long to_integer(const json& v, const std::string& where, long long lo, long long hi) {
  const std::string range = " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<long long>::max()) ||
        static_cast<long long>(u) > hi || static_cast<long long>(u) < lo)
      throw json_error(where + " must be an integer" + range);
    return static_cast<long long>(u);
  }
  if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if (i < lo || i > hi) throw json_error(where + " must be an integer" + range);
    return i;
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!(d >= static_cast<double>(lo) && d <= static_cast<double>(hi)) || d != std::floor(d))
      throw json_error(where + " must be an integer" + range);
    return static_cast<long long>(d);
  }
  throw json_error(where + " must be an integer" + range);
}

inline int to_int(const json& v, const std::string& where, int lo = std::numeric_limits<int>::min(),
                  int hi = std::numeric_limits<int>::max()) {
  return static_cast<int>(to_integer(v, where, lo, hi));
}

/// A number for output: null when not finite, else rounded to `digits` significant digits so
/// that the file shows what the tools measured, not float noise (123.456 rather than
/// 123.45600128173828).
inline json out_number(double v, int digits = 6) {
  if (!std::isfinite(v)) return nullptr;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  const double r = std::strtod(buf, nullptr);
  // Whole numbers print as integers ("3", not "3.0"), as the tools always wrote them.
  if (r == std::floor(r) && std::abs(r) < 9007199254740992.0) return static_cast<std::int64_t>(r);
  return r;
}

/// A number for output with `decimals` digits after the point (null when not finite).
inline json out_fixed(double v, int decimals) {
  if (!std::isfinite(v)) return nullptr;
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return std::strtod(buf, nullptr);
}

/// [x1, y1, x2, y2] of a segment (members a, b with x(), y()).
template <class Segment>
json out_segment(const Segment& s) {
  return json::array(
      {out_number(s.a.x()), out_number(s.a.y()), out_number(s.b.x()), out_number(s.b.y())});
}

/// [[x, y], ...] of the points in [first, last) (each with x(), y()).
template <class It>
json out_points(It first, It last) {
  json a = json::array();
  for (It it = first; it != last; ++it) a.push_back({out_number(it->x()), out_number(it->y())});
  return a;
}

/// The document as text: `indent` spaces per level (-1: one line), a final newline, invalid UTF-8
/// in strings (e.g. from file names) replaced rather than thrown.
inline std::string dump_json(const json& doc, int indent = 1) {
  return doc.dump(indent, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace doorgeom::tool
