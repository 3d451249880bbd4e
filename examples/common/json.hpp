// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A small JSON reader and writer for the tools (parameter files, ground truth, results). Reads
// RFC 8259 documents into a value tree; numbers are doubles; \u escapes outside ASCII are kept as
// UTF-8. Not for the library, which does no I/O.

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace doorgeom::tool {

struct json {
  enum class kind { null, boolean, number, string, array, object };
  kind type = kind::null;
  bool b = false;
  double n = 0;
  std::string s;
  std::vector<json> a;
  std::map<std::string, json> o;

  bool is_object() const { return type == kind::object; }
  bool is_array() const { return type == kind::array; }
  bool is_number() const { return type == kind::number; }
  /// Member `key` of an object, or nullptr.
  const json* find(const std::string& key) const {
    if (type != kind::object) return nullptr;
    auto it = o.find(key);
    return it == o.end() ? nullptr : &it->second;
  }
  double number_or(const std::string& key, double fallback) const {
    const json* v = find(key);
    return v && v->type == kind::number ? v->n : fallback;
  }

  /// Parse a document; throws std::runtime_error("json: ... at offset N") on malformed input.
  static json parse(const std::string& text) {
    std::size_t i = 0;
    json v = parse_value(text, i, 0);
    skip_ws(text, i);
    if (i != text.size()) fail("trailing characters", i);
    return v;
  }

 private:
  [[noreturn]] static void fail(const char* what, std::size_t at) {
    throw std::runtime_error(std::string("json: ") + what + " at offset " + std::to_string(at));
  }
  static void skip_ws(const std::string& t, std::size_t& i) {
    while (i < t.size() && (t[i] == ' ' || t[i] == '\n' || t[i] == '\r' || t[i] == '\t')) ++i;
  }
  static void expect(const std::string& t, std::size_t& i, const char* word) {
    for (const char* c = word; *c; ++c, ++i)
      if (i >= t.size() || t[i] != *c) fail("unexpected token", i);
  }
  static std::string parse_string(const std::string& t, std::size_t& i) {
    if (t[i] != '"') fail("expected a string", i);
    ++i;
    std::string out;
    while (true) {
      if (i >= t.size()) fail("unterminated string", i);
      const char c = t[i++];
      if (c == '"') break;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i >= t.size()) fail("unterminated escape", i);
      const char e = t[i++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          if (i + 4 > t.size()) fail("short \\u escape", i);
          const unsigned cp = static_cast<unsigned>(std::stoul(t.substr(i, 4), nullptr, 16));
          i += 4;
          if (cp < 0x80) {
            out += static_cast<char>(cp);
          } else if (cp < 0x800) {
            out += static_cast<char>(0xC0 | (cp >> 6));
            out += static_cast<char>(0x80 | (cp & 0x3F));
          } else {
            out += static_cast<char>(0xE0 | (cp >> 12));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
          }
          break;
        }
        default:
          fail("bad escape", i);
      }
    }
    return out;
  }
  static json parse_value(const std::string& t, std::size_t& i, int depth) {
    if (depth > 256) fail("nesting too deep", i);
    skip_ws(t, i);
    if (i >= t.size()) fail("unexpected end", i);
    json v;
    const char c = t[i];
    if (c == '{') {
      v.type = kind::object;
      ++i;
      skip_ws(t, i);
      if (i < t.size() && t[i] == '}') return ++i, v;
      while (true) {
        skip_ws(t, i);
        if (i >= t.size()) fail("unexpected end", i);
        std::string key = parse_string(t, i);
        skip_ws(t, i);
        if (i >= t.size() || t[i] != ':') fail("expected ':'", i);
        ++i;
        v.o[key] = parse_value(t, i, depth + 1);
        skip_ws(t, i);
        if (i < t.size() && t[i] == ',') {
          ++i;
          continue;
        }
        if (i < t.size() && t[i] == '}') {
          ++i;
          break;
        }
        fail("expected ',' or '}'", i);
      }
    } else if (c == '[') {
      v.type = kind::array;
      ++i;
      skip_ws(t, i);
      if (i < t.size() && t[i] == ']') return ++i, v;
      while (true) {
        v.a.push_back(parse_value(t, i, depth + 1));
        skip_ws(t, i);
        if (i < t.size() && t[i] == ',') {
          ++i;
          continue;
        }
        if (i < t.size() && t[i] == ']') {
          ++i;
          break;
        }
        fail("expected ',' or ']'", i);
      }
    } else if (c == '"') {
      v.type = kind::string;
      v.s = parse_string(t, i);
    } else if (c == 't') {
      expect(t, i, "true");
      v.type = kind::boolean;
      v.b = true;
    } else if (c == 'f') {
      expect(t, i, "false");
      v.type = kind::boolean;
    } else if (c == 'n') {
      expect(t, i, "null");
    } else {
      const char* begin = t.c_str() + i;
      char* end = nullptr;
      v.n = std::strtod(begin, &end);
      if (end == begin) fail("expected a value", i);
      i += static_cast<std::size_t>(end - begin);
      v.type = kind::number;
    }
    return v;
  }
};

/// Appends JSON text; the caller writes punctuation structure through these helpers.
struct json_writer {
  std::string out;
  void raw(const std::string& s) { out += s; }
  void number(double v) {
    if (!std::isfinite(v)) {
      out += "null";
      return;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    out += buf;
  }
  void string(const std::string& s) {
    out += '"';
    for (char c : s) {
      if (c == '"' || c == '\\') {
        out += '\\';
        out += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out += buf;
      } else {
        out += c;
      }
    }
    out += '"';
  }
  void key(const std::string& k) {
    string(k);
    out += ": ";
  }
  /// [x1, y1, x2, y2] of a segment (members a, b with x(), y()).
  template <class Segment>
  void segment(const Segment& s) {
    raw("[");
    number(s.a.x());
    raw(", ");
    number(s.a.y());
    raw(", ");
    number(s.b.x());
    raw(", ");
    number(s.b.y());
    raw("]");
  }
  /// [[x, y], ...] of the points in [first, last) (each with x(), y()).
  template <class It>
  void points(It first, It last) {
    raw("[");
    for (It it = first; it != last; ++it) {
      raw(it == first ? "[" : ", [");
      number(it->x());
      raw(", ");
      number(it->y());
      raw("]");
    }
    raw("]");
  }
};

}  // namespace doorgeom::tool
