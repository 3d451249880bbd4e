// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// doorgeom-synth's file encoders that need no image library: a JSON emitter (nlohmann-json), the
// ground truth as JSON (schema in docs/synth.md, "doorgeom-synth-truth/1"), depth as PFM and as
// millimetres for 16-bit PNG. Header-only so that tests can check them byte for byte.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <doorgeom/synth/render.hpp>

namespace doorgeom::synth_tool {

/// Streaming front end to nlohmann-json: objects, arrays, numbers (9 significant digits, NaN and
/// infinities as null, whole numbers as integers), strings (escaped by nlohmann-json), booleans;
/// keys keep their order. str() is the compact document.
class json_writer {
 public:
  const std::string& str() const {
    text_ = root_.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
    return text_;
  }

  json_writer& begin_object() {
    stack_.push_back(&add(nlohmann::ordered_json::object()));
    return *this;
  }
  json_writer& end_object() {
    stack_.pop_back();
    return *this;
  }
  json_writer& begin_array() {
    stack_.push_back(&add(nlohmann::ordered_json::array()));
    return *this;
  }
  json_writer& end_array() {
    stack_.pop_back();
    return *this;
  }
  json_writer& key(const std::string& k) {
    key_ = k;
    return *this;
  }
  json_writer& value(double v) {
    if (!std::isfinite(v)) return null();
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.9g", v == 0.0 ? 0.0 : v);  // no "-0"
    const double r = std::strtod(buf, nullptr);
    if (r == std::floor(r) && std::abs(r) < 9007199254740992.0)
      add(static_cast<std::int64_t>(r));
    else
      add(r);
    return *this;
  }
  json_writer& value(std::int64_t v) {
    add(v);
    return *this;
  }
  json_writer& value(std::uint64_t v) {
    add(v);
    return *this;
  }
  json_writer& value(int v) { return value(static_cast<std::int64_t>(v)); }
  json_writer& value(bool v) {
    add(v);
    return *this;
  }
  json_writer& value(const std::string& s) {
    add(s);
    return *this;
  }
  json_writer& value(const char* s) { return value(std::string(s)); }
  json_writer& null() {
    add(nullptr);
    return *this;
  }

 private:
  // Adds v to the innermost open container (under the pending key in an object) and returns it.
  // Only the innermost container grows, so the pointers to the enclosing ones stay valid.
  nlohmann::ordered_json& add(nlohmann::ordered_json v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return root_;
    }
    nlohmann::ordered_json& top = *stack_.back();
    if (top.is_object()) {
      top[key_] = std::move(v);
      return top[key_];
    }
    top.push_back(std::move(v));
    return top.back();
  }
  nlohmann::ordered_json root_;
  std::vector<nlohmann::ordered_json*> stack_;
  std::string key_;
  mutable std::string text_;
};

namespace detail {
using synth::isometry3d;
using synth::vec3d;

inline void put_vec(json_writer& j, const vec3d& v) {
  j.begin_array().value(v.x()).value(v.y()).value(v.z()).end_array();
}
inline void put_pose(json_writer& j, const isometry3d& T) {
  const Eigen::Matrix4d M = T.matrix();
  j.begin_array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) j.value(M(r, c));
  j.end_array();
}
inline void put_polygon(json_writer& j, const polygon<double>& p) {
  j.begin_array();
  for (const auto& q : p) j.begin_array().value(q.x()).value(q.y()).end_array();
  j.end_array();
}
inline void put_camera(json_writer& j, const synth::pinhole_camerad& c) {
  j.begin_object();
  j.key("width").value(c.width).key("height").value(c.height);
  j.key("fx").value(c.fx).key("fy").value(c.fy).key("cx").value(c.cx).key("cy").value(c.cy);
  j.end_object();
}
}  // namespace detail

/// The ground truth of one frame as JSON (schema "doorgeom-synth-truth/1", docs/synth.md).
inline std::string truth_json(const synth::frame_truth& t) {
  using namespace detail;
  json_writer j;
  j.begin_object();
  j.key("schema").value("doorgeom-synth-truth/1");
  j.key("preset").value(t.preset);
  j.key("seed").value(static_cast<std::uint64_t>(t.seed));
  j.key("index").value(static_cast<std::uint64_t>(t.index));
  j.key("sequence").value(t.sequence);
  j.key("frame_in_sequence").value(t.frame_in_sequence);
  j.key("camera");
  put_camera(j, t.camera);
  j.key("T_world_camera");
  put_pose(j, t.T_world_camera);
  j.key("sensor").value(synth::to_string(t.sensor));
  j.key("depth_camera");
  put_camera(j, t.depth_camera);
  j.key("T_camera_depth");
  put_pose(j, t.T_camera_depth);
  j.key("doors").begin_array();
  for (const synth::door_truth& d : t.doors) {
    j.begin_object();
    j.key("instance").value(d.instance);
    j.key("leaf_width").value(d.leaf_width).key("leaf_height").value(d.leaf_height);
    j.key("leaf_thickness").value(d.leaf_thickness).key("recess").value(d.recess);
    j.key("has_leaf")
        .value(d.has_leaf)
        .key("has_frame")
        .value(d.has_frame)
        .key("glass")
        .value(d.glass);
    j.key("handle").value(synth::to_string(d.handle));
    j.key("hinge").value(d.hinge == synth::hinge_side::left ? "left" : "right");
    j.key("opens_towards").value(d.opens_towards);
    j.key("open")
        .value(d.open)
        .key("angle")
        .value(d.angle)
        .key("signed_angle")
        .value(d.signed_angle);
    j.key("doorway_px");
    put_polygon(j, d.doorway_px);
    j.key("frame_px");
    put_polygon(j, d.frame_px);
    j.key("leaf_px");
    put_polygon(j, d.leaf_px);
    j.key("doorway_camera").begin_array();
    for (const vec3d& p : d.doorway_camera) put_vec(j, p);
    j.end_array();
    if (d.has_leaf) {
      j.key("leaf_box").begin_object().key("T_camera_box");
      put_pose(j, d.T_camera_leaf);
      j.key("size");
      put_vec(j, d.leaf_size);
      j.end_object();
      j.key("joint_axis").begin_object().key("point");
      put_vec(j, d.axis_point);
      j.key("direction");
      put_vec(j, d.axis_direction);
      j.end_object();
    } else {
      j.key("leaf_box").null();
      j.key("joint_axis").null();
    }
    if (d.has_handle) {
      j.key("handle_box").begin_object().key("T_camera_box");
      put_pose(j, d.T_camera_handle);
      j.key("size");
      put_vec(j, d.handle_size);
      j.end_object();
      j.key("handle_bbox_px").begin_array();
      for (double v : d.handle_bbox_px) j.value(v);
      j.end_array();
    } else {
      j.key("handle_box").null();
      j.key("handle_bbox_px").null();
    }
    j.key("leaf_pixels").value(static_cast<std::uint64_t>(d.leaf_pixels));
    j.key("frame_pixels").value(static_cast<std::uint64_t>(d.frame_pixels));
    j.end_object();
  }
  j.end_array();
  j.key("distractors").begin_array();
  for (const synth::distractor_truth& d : t.distractors) {
    j.begin_object();
    j.key("instance").value(d.instance).key("kind").value(synth::to_string(d.kind));
    j.key("outline_px");
    put_polygon(j, d.outline_px);
    j.key("pixels").value(static_cast<std::uint64_t>(d.pixels));
    j.end_object();
  }
  j.end_array();
  if (t.people) j.key("person_pixels").value(t.person_pixels);
  j.key("parts").begin_array();
  for (const synth::part_truth& p : t.parts) {
    j.begin_object();
    j.key("instance").value(p.instance).key("furniture").value(p.furniture);
    j.key("joint").value(p.revolute ? "revolute" : "prismatic");
    j.key("T_camera_panel");
    put_pose(j, p.T_camera_panel);
    j.key("size");
    put_vec(j, p.size);
    j.key("T_camera_joint");
    put_pose(j, p.T_camera_joint);
    j.key("state").value(p.state).key("opening_direction").value(p.opening_direction);
    j.key("front_px");
    put_polygon(j, p.front_px);
    j.key("pixels").value(static_cast<std::uint64_t>(p.pixels));
    j.end_object();
  }
  j.end_array();
  j.key("segments").begin_array();
  for (const synth::segment_truth& s : t.segments) {
    j.begin_object();
    j.key("x1")
        .value(s.seg.a.x())
        .key("y1")
        .value(s.seg.a.y())
        .key("x2")
        .value(s.seg.b.x())
        .key("y2")
        .value(s.seg.b.y());
    j.key("kind").value(synth::to_string(s.kind)).key("instance").value(s.instance);
    j.key("depth_a")
        .value(s.depth_a)
        .key("depth_b")
        .value(s.depth_b)
        .key("contrast")
        .value(s.contrast);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  std::string out = j.str();
  out += '\n';
  return out;
}

/// A float image as a PFM file ("Pf", one channel, little-endian: scale -1, rows bottom to top).
/// NaN (missing depth) is kept as NaN.
inline std::string pfm_string(const image<float>& img) {
  std::string out =
      "Pf\n" + std::to_string(img.width()) + " " + std::to_string(img.height()) + "\n-1.0\n";
  out.reserve(out.size() +
              4 * static_cast<std::size_t>(img.width()) * static_cast<std::size_t>(img.height()));
  for (int y = img.height() - 1; y >= 0; --y)
    for (int x = 0; x < img.width(); ++x) {
      float v = img(x, y);
      std::uint32_t u;
      std::memcpy(&u, &v, 4);
      const char b[4] = {static_cast<char>(u & 0xFFu), static_cast<char>((u >> 8) & 0xFFu),
                         static_cast<char>((u >> 16) & 0xFFu),
                         static_cast<char>((u >> 24) & 0xFFu)};
      out.append(b, 4);
    }
  return out;
}

/// Depth in metres to 16-bit millimetres (0 = missing, values above 65.535 m saturate).
inline image<std::uint16_t> depth_to_mm(const image<float>& depth) {
  image<std::uint16_t> mm(depth.width(), depth.height(), 0);
  for (int y = 0; y < depth.height(); ++y)
    for (int x = 0; x < depth.width(); ++x) {
      const float z = depth(x, y);
      if (std::isfinite(z) && z > 0)
        mm(x, y) = static_cast<std::uint16_t>(std::min(65535.0, std::round(double(z) * 1000.0)));
    }
  return mm;
}

}  // namespace doorgeom::synth_tool
