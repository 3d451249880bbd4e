// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <doorgeom/io/pcd_read.hpp>
#include <doorgeom/io/pcd_write.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_io_pcd_read {

namespace {
using V = Eigen::Vector3f;

// A small LZF compressor for the tests (greedy, 256-byte window): literal runs and back
// references, the two token kinds the reader must decode.
std::vector<unsigned char> lzf_compress(const std::vector<unsigned char>& in) {
  std::vector<unsigned char> out;
  std::vector<unsigned char> lit;
  auto flush = [&]() {
    std::size_t k = 0;
    while (k < lit.size()) {
      const std::size_t n = std::min<std::size_t>(32, lit.size() - k);
      out.push_back(static_cast<unsigned char>(n - 1));
      out.insert(out.end(), lit.begin() + static_cast<std::ptrdiff_t>(k),
                 lit.begin() + static_cast<std::ptrdiff_t>(k + n));
      k += n;
    }
    lit.clear();
  };
  std::size_t i = 0;
  while (i < in.size()) {
    std::size_t best_len = 0, best_off = 0;
    for (std::size_t off = 1; off <= std::min<std::size_t>(i, 256); ++off) {
      std::size_t len = 0;
      while (i + len < in.size() && len < 264 && in[i + len] == in[i - off + len]) ++len;
      if (len > best_len) {
        best_len = len;
        best_off = off;
      }
    }
    if (best_len >= 3) {
      flush();
      const std::size_t l = best_len - 2, o = best_off - 1;
      if (l < 7) {
        out.push_back(static_cast<unsigned char>((l << 5) | (o >> 8)));
      } else {
        out.push_back(static_cast<unsigned char>((7u << 5) | (o >> 8)));
        out.push_back(static_cast<unsigned char>(l - 7));
      }
      out.push_back(static_cast<unsigned char>(o & 0xff));
      i += best_len;
    } else {
      lit.push_back(in[i++]);
    }
  }
  flush();
  return out;
}

std::vector<V> sample_points(std::size_t n) {
  std::vector<V> p;
  for (std::size_t i = 0; i < n; ++i)
    p.emplace_back(0.01f * float(i % 7), -0.5f + 0.001f * float(i), 2.0f + 0.25f * float(i % 3));
  p[3] = V(std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::quiet_NaN(),
           std::numeric_limits<float>::quiet_NaN());
  return p;
}

std::string header(const std::string& data, std::size_t w, std::size_t h) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x rgb y z normal\nSIZE 4 "
         "4 4 4 4\n"
         "TYPE F U F F F\nCOUNT 1 1 1 1 3\nWIDTH " +
         std::to_string(w) + "\nHEIGHT " + std::to_string(h) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(w * h) + "\nDATA " + data + "\n";
}

void expect_same(const doorgeom::point_cloud& c, const std::vector<V>& p) {
  ASSERT_EQ(c.points.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p[i].x())) {
      EXPECT_TRUE(std::isnan(c.points[i].x()));
      continue;
    }
    EXPECT_EQ(c.points[i], p[i]) << i;
  }
}

// Record layout x, rgb, y, z, normal[3] = 7 floats-worth of 4 bytes.
std::vector<unsigned char> records(const std::vector<V>& p, bool field_major) {
  const std::size_t n = p.size();
  std::vector<unsigned char> b(n * 28, 0xAB);
  auto put = [&](std::size_t off, float v) { std::memcpy(b.data() + off, &v, 4); };
  for (std::size_t i = 0; i < n; ++i) {
    if (field_major) {  // x block, rgb block, y block, z block, normal block
      put(i * 4, p[i].x());
      put(n * 8 + i * 4, p[i].y());
      put(n * 12 + i * 4, p[i].z());
    } else {
      put(i * 28, p[i].x());
      put(i * 28 + 8, p[i].y());
      put(i * 28 + 12, p[i].z());
    }
  }
  return b;
}
}  // namespace

TEST(io_pcd_read, lzf_tokens) {
  const unsigned char s1[] = {1, 'a', 'b', 0x40, 1};  // "ab" + copy 4 from 2 back
  std::vector<unsigned char> buf(16);
  unsigned char* out = buf.data();
  ASSERT_EQ(doorgeom::detail::lzf_decompress(s1, sizeof s1, out, buf.size()), 6u);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(out), 6), "ababab");
  const unsigned char s2[] = {0, 'x', 0xE0, 3, 0};  // "x" + copy (7 + 3 + 2) = 12 from 1 back
  ASSERT_EQ(doorgeom::detail::lzf_decompress(s2, sizeof s2, out, buf.size()), 13u);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(out), 13), std::string(13, 'x'));
  const unsigned char bad_ref[] = {0, 'x', 0x20, 5};  // reference before the start
  EXPECT_EQ(doorgeom::detail::lzf_decompress(bad_ref, sizeof bad_ref, out, buf.size()),
            std::size_t(-1));
  const unsigned char truncated[] = {5, 'a', 'b'};
  EXPECT_EQ(doorgeom::detail::lzf_decompress(truncated, sizeof truncated, out, buf.size()),
            std::size_t(-1));
  EXPECT_EQ(doorgeom::detail::lzf_decompress(s2, sizeof s2, out, 5), std::size_t(-1));  // overflow
}

TEST(io_pcd_read, ascii_binary_and_compressed_agree) {
  const auto p = sample_points(60);
  // ascii
  std::string a = header("ascii", 60, 1);
  for (const auto& q : p) {
    char line[160];
    std::snprintf(line, sizeof line, "%.9g 4278190080 %.9g %.9g 0 0 1\n", double(q.x()),
                  double(q.y()), double(q.z()));
    a += std::isfinite(q.x()) ? std::string(line) : std::string("nan 0 nan nan nan nan nan\n");
  }
  const auto ca = doorgeom::parse_pcd(a.data(), a.size());
  EXPECT_EQ(ca.height, 1u);
  expect_same(ca, p);
  // binary, organized 10 x 6
  std::string b = header("binary", 10, 6);
  const auto rb = records(p, false);
  b.append(reinterpret_cast<const char*>(rb.data()), rb.size());
  const auto cb = doorgeom::parse_pcd(b.data(), b.size());
  EXPECT_EQ(cb.width, 10u);
  EXPECT_EQ(cb.height, 6u);
  EXPECT_TRUE(cb.view().is_organized());
  expect_same(cb, p);
  // binary_compressed
  const auto raw = records(p, true);
  const auto comp = lzf_compress(raw);
  std::vector<unsigned char> check(raw.size());
  ASSERT_EQ(doorgeom::detail::lzf_decompress(comp.data(), comp.size(), check.data(), check.size()),
            raw.size());
  ASSERT_EQ(check, raw);
  std::string c = header("binary_compressed", 10, 6);
  const std::uint32_t cs = static_cast<std::uint32_t>(comp.size()),
                      us = static_cast<std::uint32_t>(raw.size());
  c.append(reinterpret_cast<const char*>(&cs), 4);
  c.append(reinterpret_cast<const char*>(&us), 4);
  c.append(reinterpret_cast<const char*>(comp.data()), comp.size());
  expect_same(doorgeom::parse_pcd(c.data(), c.size()), p);
  // corrupt: truncated compressed block
  std::string t = c.substr(0, c.size() - 5);
  EXPECT_THROW((void)doorgeom::parse_pcd(t.data(), t.size()), doorgeom::invalid_argument);
}

TEST(io_pcd_read, other_types_and_malformed_headers) {
  // double x y z and a uint8 extra, version 0.6 style without COUNT.
  std::string h =
      "VERSION .6\nFIELDS x y z i\nSIZE 8 8 8 1\nTYPE F F F U\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA "
      "binary\n";
  const double v[2][3] = {{1.5, -2.25, 3.0}, {0.125, 4.0, -1.0}};
  for (const auto& r : v) {
    h.append(reinterpret_cast<const char*>(r), 24);
    h.push_back('\x07');
  }
  const auto c = doorgeom::parse_pcd(h.data(), h.size());
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[1], V(0.125f, 4.0f, -1.0f));
  const std::vector<std::string> bad = {"",  // empty
                                        "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 "
                                        "1\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2\n",  // no z
                                        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH "
                                        "1\nPOINTS 1\nDATA ascii\n1 2 3\n",  // SIZE count
                                        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH "
                                        "2\nPOINTS 2\nDATA ascii\n1 2 3\n",  // short
                                        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH "
                                        "3\nHEIGHT 2\nPOINTS 5\nDATA ascii\n",  // w*h
                                        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH "
                                        "1\nPOINTS 1\nDATA lzma\n",  // data kind
                                        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH "
                                        "1\nPOINTS 1\nDATA binary\n\x01\x02",  // short binary
                                        "VERSION 0.7\nFIELDS x y z\nSIZE 3 4 4\nTYPE F F F\nWIDTH "
                                        "1\nPOINTS 1\nDATA ascii\n1 2 3\n",  // size 3
                                        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH "
                                        "1\nPOINTS 1\nDATA ascii\n1 two 3\n",  // value
                                        "hello world\n"};
  for (const auto& s : bad)
    EXPECT_THROW((void)doorgeom::parse_pcd(s.data(), s.size()), doorgeom::invalid_argument) << s;
  EXPECT_THROW((void)doorgeom::read_pcd("/nonexistent/cloud.pcd"), doorgeom::invalid_argument);
  // Zero points is a valid, empty cloud.
  const char emp[] =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\nPOINTS 0\nDATA "
      "binary_compressed\n\0\0\0\0\0\0\0\0";
  EXPECT_TRUE(doorgeom::parse_pcd(emp, sizeof emp - 1).points.empty());
}

TEST(io_pcd_read, office1_binary_compressed) {
  const std::string path = std::string(DOORGEOM_SHARED_DATA_DIR) + "/pcl-office1/office1.pcd";
  if (!std::ifstream(path)) GTEST_SKIP() << "shared data absent: " << path;
  const auto c = doorgeom::read_pcd(path);
  EXPECT_EQ(c.width, 640u);
  EXPECT_EQ(c.height, 480u);
  std::size_t valid = 0;
  for (const auto& p : c.points) valid += std::isfinite(p.sum()) ? 1u : 0u;
  EXPECT_GT(valid, 200000u);
  EXPECT_LT(valid, 307200u);
  // The centre pixel sees the door at about 5.1 m (the cloud's own metric).
  EXPECT_NEAR(c.points[240 * 640 + 310].z(), 5.13f, 0.1f);
}

// --- malformed input: limits, overflow and strict parsing
// -----------------------------------------
namespace {
std::string xyz_header(const std::string& data, const std::string& width, const std::string& height,
                       const std::string& points, const std::string& size = "4 4 4",
                       const std::string& type = "F F F") {
  return "VERSION 0.7\nFIELDS x y z\nSIZE " + size + "\nTYPE " + type + "\nCOUNT 1 1 1\nWIDTH " +
         width + "\nHEIGHT " + height + "\nPOINTS " + points + "\nDATA " + data + "\n";
}
std::string message_of(const std::string& s, const doorgeom::pcd_read_params& p = {}) {
  try {
    (void)doorgeom::parse_pcd(s.data(), s.size(), p);
  } catch (const doorgeom::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(io_pcd_read, declared_points_checked_against_the_data_before_allocating) {
  // 10^12 points in a 150-byte ascii file: rejected before a 12 TB resize.
  const std::string a = xyz_header("ascii", "1000000000000", "1", "1000000000000") + "1 2 3\n";
  doorgeom::pcd_read_params unlimited;
  unlimited.max_points = std::numeric_limits<std::size_t>::max();
  EXPECT_NE(message_of(a, unlimited).find("ascii data ends early"), std::string::npos)
      << message_of(a, unlimited);
  // The default limit names its parameter.
  EXPECT_NE(message_of(a).find("pcd_read_params.max_points"), std::string::npos) << message_of(a);
  // 300 M binary points with 12 bytes of data.
  const std::string b = xyz_header("binary", "300000000", "1", "300000000") + std::string(12, '\0');
  EXPECT_NE(message_of(b, unlimited).find("binary data ends early"), std::string::npos);
  // binary_compressed declaring 3.6 GB uncompressed in a few bytes: rejected before the buffer.
  std::string c = xyz_header("binary_compressed", "300000000", "1", "300000000");
  const std::uint32_t cs = 4, us = 3600000000u;
  c.append(reinterpret_cast<const char*>(&cs), 4);
  c.append(reinterpret_cast<const char*>(&us), 4);
  c.append("\x01\x00\x00\x00", 4);
  EXPECT_NE(message_of(c, unlimited).find("exceeds what the compressed size holds"),
            std::string::npos)
      << message_of(c, unlimited);
}

TEST(io_pcd_read, width_times_height_overflow_is_rejected) {
  // 4611686018427387905 x 4 wraps to 4 in 64 bits.
  const std::string s =
      xyz_header("ascii", "4611686018427387905", "4", "4") + "1 2 3\n4 5 6\n7 8 9\n1 1 1\n";
  EXPECT_NE(message_of(s).find("WIDTH * HEIGHT overflows"), std::string::npos) << message_of(s);
  // The view itself refuses such a grid as well.
  const float xyz[12] = {};
  EXPECT_THROW((void)doorgeom::cloud_view(xyz, 4, 12, 4, std::size_t(4611686018427387905ull), 4),
               doorgeom::invalid_argument);
}

TEST(io_pcd_read, strict_types_sizes_and_numbers) {
  const std::string pts = "1 2 3\n";
  // Unknown TYPE letters and sizes a type does not have.
  EXPECT_NE(message_of(xyz_header("ascii", "1", "1", "1", "4 4 4", "X X X") + pts)
                .find("TYPE must be F, I or U"),
            std::string::npos);
  EXPECT_NE(message_of(xyz_header("ascii", "1", "1", "1", "2 4 4", "F F F") + pts)
                .find("SIZE 2 is not a size of TYPE F"),
            std::string::npos);
  EXPECT_NE(message_of(xyz_header("ascii", "1", "1", "1", "4 4 4", "FF F F") + pts).find("TYPE"),
            std::string::npos);
  // Numbers are whole tokens.
  EXPECT_NE(message_of(xyz_header("ascii", "1", "1", "1") + "1abc 2 3\n").find("bad ascii value"),
            std::string::npos);
  EXPECT_NE(message_of(xyz_header("ascii", "1abc", "1", "1") + pts).find("WIDTH"),
            std::string::npos);
  EXPECT_NE(message_of(xyz_header("ascii", "1", "1", "-1") + pts).find("POINTS"),
            std::string::npos);
  EXPECT_NE(
      message_of(xyz_header("ascii", "1", "1", "99999999999999999999999") + pts).find("too large"),
      std::string::npos);
  EXPECT_NE(message_of(xyz_header("ascii", "1 2", "1", "1") + pts).find("exactly one value"),
            std::string::npos);
  // The well-formed file still reads, nan included.
  const std::string ok = xyz_header("ascii", "2", "1", "2") + "1 2 3\nnan nan nan\n";
  const auto c = doorgeom::parse_pcd(ok.data(), ok.size());
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[0], V(1, 2, 3));
  EXPECT_TRUE(std::isnan(c.points[1].x()));
}

TEST(io_pcd_read, read_pcd_names_the_file_and_rejects_directories) {
  const std::string dir = ::testing::TempDir();
  try {
    (void)doorgeom::read_pcd(dir);
    ADD_FAILURE() << "a directory was read";
  } catch (const doorgeom::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  const std::string path = dir + "/doorgeom_bad_type.pcd";
  {
    std::ofstream f(path, std::ios::binary);
    f << xyz_header("ascii", "1", "1", "1", "4 4 4", "X X X") << "1 2 3\n";
  }
  try {
    (void)doorgeom::read_pcd(path);
    ADD_FAILURE() << "a bad TYPE was read";
  } catch (const doorgeom::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": TYPE"), std::string::npos) << e.what();
  }
  doorgeom::pcd_read_params tiny;
  tiny.max_file_bytes = 16;
  EXPECT_THROW((void)doorgeom::read_pcd(path, tiny), doorgeom::invalid_argument);
  std::remove(path.c_str());
}

// read_pcd and write_pcd share one namespace and one error style: both throw
// doorgeom::invalid_argument naming the file. What write_pcd writes, read_pcd reads back.
TEST(io_pcd_read, write_pcd_round_trips_and_throws_naming_the_file) {
  const std::vector<Eigen::Vector3f> pts = {Eigen::Vector3f(1.5f, -2.0f, 3.25f),
                                            Eigen::Vector3f(0.0f, 0.5f, 7.0f)};
  const std::string path = ::testing::TempDir() + "/doorgeom_write_round_trip.pcd";
  for (const auto format : {doorgeom::pcd_format::ascii, doorgeom::pcd_format::binary}) {
    doorgeom::write_pcd(path, doorgeom::make_cloud_view(pts), format);
    const doorgeom::point_cloud back = doorgeom::read_pcd(path);
    ASSERT_EQ(back.points.size(), pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(back.points[i], pts[i]);
  }
  std::remove(path.c_str());
  const std::string missing = ::testing::TempDir() + "/no_such_dir/x.pcd";
  try {
    doorgeom::write_pcd(missing, doorgeom::make_cloud_view(pts));
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const doorgeom::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("write_pcd: " + missing + ": cannot open"),
              std::string::npos)
        << e.what();
  }
  std::ifstream full("/dev/full");
  if (full.good()) {  // Linux: every write fails with ENOSPC
    EXPECT_THROW(doorgeom::write_pcd("/dev/full", doorgeom::make_cloud_view(pts)),
                 doorgeom::invalid_argument);
  }
}

}  // namespace test_io_pcd_read
