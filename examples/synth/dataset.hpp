// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// doorgeom-synth's file encoders that need no image library: the ground truth as JSON (schema
// "doorgeom-synth-truth/1" in docs/synth.md, written with examples/common/json.hpp), depth as PFM
// and as millimetres for 16-bit PNG. Header-only so that tests can check them byte for byte.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <doorgeom/synth/render.hpp>

#include "json.hpp"

namespace doorgeom::synth_tool {

namespace detail {
using synth::isometry3d;
using synth::vec3d;

/// A number as the dataset files write it: 9 significant digits (every float reads back
/// exactly), whole numbers as integers, NaN and infinities as null, no "-0".
inline tool::json num(double v) {
  return tool::out_number(v, 9);
}

inline tool::json vec(const vec3d& v) {
  return {num(v.x()), num(v.y()), num(v.z())};
}

/// A pose as its 16 matrix entries, row-major.
inline tool::json pose(const isometry3d& T) {
  const Eigen::Matrix4d M = T.matrix();
  tool::json a = tool::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.push_back(num(M(r, c)));
  return a;
}

inline tool::json points(const polygon<double>& p) {
  tool::json a = tool::json::array();
  for (const auto& q : p) a.push_back({num(q.x()), num(q.y())});
  return a;
}

inline tool::json camera(const synth::pinhole_camerad& c) {
  return {{"width", c.width}, {"height", c.height}, {"fx", num(c.fx)},
          {"fy", num(c.fy)},  {"cx", num(c.cx)},    {"cy", num(c.cy)}};
}

inline tool::json box(const isometry3d& T, const vec3d& size) {
  return {{"T_camera_box", pose(T)}, {"size", vec(size)}};
}

inline tool::json door(const synth::door_truth& d) {
  tool::json o = {{"instance", d.instance},
                  {"leaf_width", num(d.leaf_width)},
                  {"leaf_height", num(d.leaf_height)},
                  {"leaf_thickness", num(d.leaf_thickness)},
                  {"recess", num(d.recess)},
                  {"has_leaf", d.has_leaf},
                  {"has_frame", d.has_frame},
                  {"glass", d.glass},
                  {"handle", synth::to_string(d.handle)},
                  {"hinge", d.hinge == synth::hinge_side::left ? "left" : "right"},
                  {"opens_towards", d.opens_towards},
                  {"open", d.open},
                  {"angle", num(d.angle)},
                  {"signed_angle", num(d.signed_angle)},
                  {"doorway_px", points(d.doorway_px)},
                  {"frame_px", points(d.frame_px)},
                  {"leaf_px", points(d.leaf_px)}};
  tool::json& corners = o["doorway_camera"] = tool::json::array();
  for (const vec3d& p : d.doorway_camera) corners.push_back(vec(p));
  o["leaf_box"] = d.has_leaf ? box(d.T_camera_leaf, d.leaf_size) : tool::json(nullptr);
  o["joint_axis"] =
      d.has_leaf ? tool::json{{"point", vec(d.axis_point)}, {"direction", vec(d.axis_direction)}}
                 : tool::json(nullptr);
  o["handle_box"] = d.has_handle ? box(d.T_camera_handle, d.handle_size) : tool::json(nullptr);
  tool::json bbox = nullptr;
  if (d.has_handle) {
    bbox = tool::json::array();
    for (double v : d.handle_bbox_px) bbox.push_back(num(v));
  }
  o["handle_bbox_px"] = bbox;
  o["leaf_pixels"] = static_cast<std::uint64_t>(d.leaf_pixels);
  o["frame_pixels"] = static_cast<std::uint64_t>(d.frame_pixels);
  return o;
}

inline tool::json part(const synth::part_truth& p) {
  return {{"instance", p.instance},
          {"furniture", p.furniture},
          {"joint", p.revolute ? "revolute" : "prismatic"},
          {"T_camera_panel", pose(p.T_camera_panel)},
          {"size", vec(p.size)},
          {"T_camera_joint", pose(p.T_camera_joint)},
          {"state", num(p.state)},
          {"opening_direction", p.opening_direction},
          {"front_px", points(p.front_px)},
          {"pixels", static_cast<std::uint64_t>(p.pixels)}};
}

inline tool::json segment(const synth::segment_truth& s) {
  return {{"x1", num(s.seg.a.x())},           {"y1", num(s.seg.a.y())},
          {"x2", num(s.seg.b.x())},           {"y2", num(s.seg.b.y())},
          {"kind", synth::to_string(s.kind)}, {"instance", s.instance},
          {"depth_a", num(s.depth_a)},        {"depth_b", num(s.depth_b)},
          {"contrast", num(s.contrast)}};
}
}  // namespace detail

/// The ground truth of one frame as a JSON document (schema "doorgeom-synth-truth/1",
/// docs/synth.md).
inline tool::json truth_document(const synth::frame_truth& t) {
  using namespace detail;
  tool::json j = {{"schema", "doorgeom-synth-truth/1"},
                  {"preset", t.preset},
                  {"seed", static_cast<std::uint64_t>(t.seed)},
                  {"index", static_cast<std::uint64_t>(t.index)},
                  {"sequence", t.sequence},
                  {"frame_in_sequence", t.frame_in_sequence},
                  {"camera", camera(t.camera)},
                  {"T_world_camera", pose(t.T_world_camera)},
                  {"sensor", synth::to_string(t.sensor)},
                  {"depth_camera", camera(t.depth_camera)},
                  {"T_camera_depth", pose(t.T_camera_depth)}};
  tool::json& doors = j["doors"] = tool::json::array();
  for (const synth::door_truth& d : t.doors) doors.push_back(door(d));
  tool::json& distractors = j["distractors"] = tool::json::array();
  for (const synth::distractor_truth& d : t.distractors)
    distractors.push_back({{"instance", d.instance},
                           {"kind", synth::to_string(d.kind)},
                           {"outline_px", points(d.outline_px)},
                           {"pixels", static_cast<std::uint64_t>(d.pixels)}});
  if (t.people) j["person_pixels"] = t.person_pixels;
  tool::json& parts = j["parts"] = tool::json::array();
  for (const synth::part_truth& p : t.parts) parts.push_back(part(p));
  tool::json& segments = j["segments"] = tool::json::array();
  for (const synth::segment_truth& s : t.segments) segments.push_back(segment(s));
  return j;
}

/// The ground truth file's text: the document on one line, then a newline.
inline std::string truth_json(const synth::frame_truth& t) {
  return tool::dump_json(truth_document(t), -1);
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
