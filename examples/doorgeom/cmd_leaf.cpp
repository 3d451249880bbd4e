// SPDX-License-Identifier: BSD-3-Clause
// `doorgeom detect leaf CLOUD.pcd [--json OUT] [--overlay OUT.png] [--preset P] [--params FILE]
// [--up X,Y,Z] [--all]`: closed door leaves in a PCD point cloud (door-leaf-detection-3d-sensor),
// printed as JSON, and optionally drawn on the cloud's depth.
// `doorgeom eval leaf DATASET_DIR [--preset P] [--params FILE] [--up X,Y,Z]`: detection rates in
// the layout of the paper's Table II over a directory of PCD files. docs/cli.md describes both.
#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <doorgeom/detect/door_leaf_detector.hpp>
#include <doorgeom/io/pcd_read.hpp>

#include "cli.hpp"
#include "cloud_projection.hpp"
#include "door_leaf_options.hpp"
#include "draw.hpp"
#include "image_io.hpp"
#include "json.hpp"
#include "output_file.hpp"

namespace {

using doorgeom::tool::usage_error;

using doorgeom::tool::json;
using doorgeom::tool::out_fixed;

json num(double v) {
  return out_fixed(v, 4);
}

json vec(const Eigen::Vector3f& p) {
  return json::array({num(p.x()), num(p.y()), num(p.z())});
}

json door_json(const doorgeom::door_leaf& d) {
  json o;
  o["confidence"] = num(d.confidence);
  o["width"] = num(d.width);
  o["height"] = num(d.height);
  o["plane"] = {num(d.plane.normal.x()), num(d.plane.normal.y()), num(d.plane.normal.z()),
                num(d.plane.d)};
  o["corners"] = json::array();
  for (std::size_t k = 0; k < 4; ++k) o["corners"].push_back(vec(d.corners[k]));
  if (d.has_handle) {
    json h = {{"width", num(d.handle_width)},
              {"height", num(d.handle_height)},
              {"floor", num(d.handle_floor)},
              {"frame", num(d.handle_frame)},
              {"corners", json::array()}};
    for (std::size_t k = 0; k < 4; ++k) h["corners"].push_back(vec(d.handle_corners[k]));
    o["handle"] = h;
  } else {
    o["handle"] = nullptr;
  }
  o["measured"] = json::object();
  o["ratings"] = json::object();
  for (std::size_t k = 0; k < 8; ++k) {
    o["measured"][doorgeom::door_leaf_measure_names[k]] = num(d.measured[k]);
    o["ratings"][doorgeom::door_leaf_measure_names[k]] = num(d.ratings[k]);
  }
  return o;
}

/// The detector on one cloud: the one call into the library's pipeline.
void detect(const doorgeom::point_cloud& cloud, const doorgeom::door_leaf_params& params,
            doorgeom::door_leaf_workspace& ws, doorgeom::door_leaf_result& res) {
  doorgeom::detect_door_leaves(cloud.view(), params, ws, res);
}

/// The value of --up: three finite numbers X,Y,Z, not all zero (normalized by the detector).
Eigen::Vector3f parse_up(const std::string& text) {
  const std::string rule =
      "--up must be three numbers X,Y,Z, not all zero (e.g. 0,0,1), not '" + text + "'";
  Eigen::Vector3f up;
  std::stringstream ss(text);
  std::string cell;
  int k = 0;
  while (std::getline(ss, cell, ',')) {
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (k >= 3 || cell.empty() || *end != '\0' || !std::isfinite(v)) throw usage_error{rule};
    up[k++] = static_cast<float>(v);
  }
  if (k != 3 || (!text.empty() && text.back() == ',') || up.norm() == 0.0f) throw usage_error{rule};
  return up;
}

/// The picture of `detect leaf --overlay`: the cloud's depth (distance from the fitted camera
/// centre: near bright) as the image, each door's outline projected into it (green, confidence
/// label), its handle (red), with a legend. Organized clouds only.
void draw_leaf_overlay(doorgeom::tool::output_file& out, const doorgeom::cloud_view& c,
                       const std::vector<doorgeom::door_leaf>& doors) {
  Eigen::Matrix<double, 3, 4> P;
  if (!doorgeom::tool::fit_projection(c, P))
    throw usage_error{
        "--overlay needs an organized cloud from one camera (WIDTH x HEIGHT with "
        "HEIGHT > 1); this one is not"};
  // Camera centre: the null vector of P.
  const Eigen::Vector3d centre = -P.leftCols<3>().inverse() * P.col(3);
  const std::size_t w = c.width(), h = c.height();
  std::vector<double> range(w * h, std::numeric_limits<double>::quiet_NaN());
  double lo = 1e300, hi = -1e300;
  for (std::size_t v = 0; v < h; ++v)
    for (std::size_t u = 0; u < w; ++u) {
      const Eigen::Vector3f p = c.at(u, v);
      if (!p.allFinite()) continue;
      const double r = (p.cast<double>() - centre).norm();
      range[v * w + u] = r;
      lo = std::min(lo, r), hi = std::max(hi, r);
    }
  doorgeom::tool::canvas cv(static_cast<int>(w), static_cast<int>(h), {0, 0, 40});  // missing: navy
  for (std::size_t i = 0; i < range.size(); ++i)
    if (std::isfinite(range[i])) {
      const double t = hi > lo ? (range[i] - lo) / (hi - lo) : 0.0;
      const auto g = static_cast<std::uint8_t>(220 - 180 * t);
      cv.put(static_cast<int>(i % w), static_cast<int>(i / w), {g, g, g});
    }
  const int scale = doorgeom::tool::text_scale(cv.height);
  auto project = [&](const std::array<Eigen::Vector3f, 4>& corners) {
    std::vector<Eigen::Vector2d> q;
    for (const auto& X : corners) q.push_back((P * X.cast<double>().homogeneous()).hnormalized());
    return q;
  };
  for (const auto& d : doors) {
    const auto q = project(d.corners);
    cv.fill_convex(q, {0, 230, 80}, 0.25);
    cv.polygon(q, {0, 255, 90}, 1 + 2 * scale);
    if (d.has_handle) cv.polygon(project(d.handle_corners), {255, 40, 40}, 1 + scale);
    char label[32];
    std::snprintf(label, sizeof label, "%.2f", d.confidence);
    double top = 1e300, left = 1e300;
    for (const auto& p : q) top = std::min(top, p.y()), left = std::min(left, p.x());
    cv.label(static_cast<int>(left) + 3 * scale, static_cast<int>(top) + 3 * scale, label,
             {0, 255, 90}, scale);
  }
  cv.legend({{{0, 255, 90}, "door leaves (confidence)"},
             {{255, 40, 40}, "handles"},
             {{220, 220, 220}, "depth: near bright"}},
            scale);
  if (!doorgeom::tool::write_png_rgb8(out.temp_path(), cv.width, cv.height, cv.pixels.data()))
    throw doorgeom::tool::io_error{"cannot write " + out.path()};
}

/// The options every leaf command shares: --preset, --params, --dump-params, --up.
struct leaf_cli {
  std::string preset = "improved", params_path, up;
  bool dump_params = false;

  void add(CLI::App& app) {
    app.add_option("--preset", preset, doorgeom::tool::preset_help());
    app.add_option("--params", params_path,
                   "parameter file (JSON, schema doorgeom.door_leaf_params.v1; docs/cli.md): its "
                   "preset, then each key overrides one field");
    app.add_flag("--dump-params", dump_params,
                 "print the effective parameters as a --params file and exit (no input needed)");
    app.add_option("--up", up,
                   "world up in the cloud's frame as X,Y,Z (default 0,-1,0: a camera's optical "
                   "frame, y down; 0,0,1 for a z-up body frame, ROS REP 103)");
  }

  /// The effective options (--up applied last); prints them and returns false for --dump-params.
  bool options(const CLI::App& app, doorgeom::tool::door_leaf_options& o) const {
    o = doorgeom::tool::door_leaf_options_from(preset, app.count("--preset") > 0, params_path);
    if (!up.empty()) o.params.up = parse_up(up);
    if (!dump_params) return true;
    doorgeom::tool::write_stdout(
        doorgeom::tool::dump_json(doorgeom::tool::door_leaf_options_json(o), 2));
    return false;
  }
};

int run_detect(const std::vector<std::string>& args) {
  CLI::App app{
      "Closed door leaves in a PCD point cloud (door-leaf-detection-3d-sensor): plane, "
      "frame lines, handle, Table I rating; JSON on stdout or into --json",
      "doorgeom detect leaf"};
  doorgeom::tool::init_app(app);
  std::string in, json_out, overlay;
  bool all = false;
  leaf_cli common;
  app.add_option("CLOUD", in, "PCD file (ASCII or binary; organized or not; metres)");
  app.add_option("--json", json_out, "write the result here instead of stdout");
  app.add_option("--overlay", overlay,
                 "a PNG of the cloud's depth with the doors and handles projected into it "
                 "(organized clouds; the camera is fitted to the cloud)");
  app.add_flag("--all", all,
               "list every rated candidate, also those below the confidence threshold");
  common.add(app);
  if (!doorgeom::tool::parse_args(app, args)) return 0;
  doorgeom::tool::door_leaf_options opt;
  if (!common.options(app, opt)) return 0;
  if (in.empty()) throw usage_error{"CLOUD is required (see doorgeom detect leaf --help)"};
  const auto& params = opt.params;
  const doorgeom::point_cloud cloud = doorgeom::read_pcd(in);
  doorgeom::door_leaf_workspace ws;
  const auto t0 = std::chrono::steady_clock::now();
  doorgeom::door_leaf_result res;
  detect(cloud, params, ws, res);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  json o;
  o["schema"] = "doorgeom.door_leaves.v1";
  o["file"] = in;  // escaped by the writer: any path is valid JSON
  o["points"] = cloud.points.size();
  o["width"] = cloud.view().width();
  o["height"] = cloud.view().height();
  o["downsampled"] = res.downsampled_points;
  o["regions"] = res.regions;
  o["preset"] = opt.preset;
  o["up"] = vec(params.up.normalized());
  o["milliseconds"] = num(ms);
  o["threshold"] = num(params.confidence_threshold);
  o["doors"] = json::array();
  for (const auto& d : all ? res.candidates : res.doors) o["doors"].push_back(door_json(d));
  const std::string text = doorgeom::tool::dump_json(o, 2);
  // Every output goes to a temporary file first; all are renamed only when all are written.
  std::vector<doorgeom::tool::output_file> outputs;
  if (!overlay.empty()) {
    outputs.emplace_back(overlay);
    draw_leaf_overlay(outputs.back(), cloud.view(), all ? res.candidates : res.doors);
  }
  if (json_out.empty()) {
    doorgeom::tool::write_stdout(text);
  } else {
    outputs.emplace_back(json_out);
    outputs.back().write(text);
  }
  for (auto& f : outputs) f.commit();
  if (!json_out.empty()) std::printf("%zu door(s) -> %s\n", res.doors.size(), json_out.c_str());
  return 0;
}

struct row {
  std::string file;
  int label;
  double distance, angle;
};

/// A number that is the whole of `field` (strtod; "nan", "inf" and hex are rejected).
bool parse_csv_number(const std::string& field, double& out) {
  if (field.empty()) return false;
  for (const char c : field)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
          c == 'e' || c == 'E'))
      return false;
  char* end = nullptr;
  out = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && std::isfinite(out);
}

/// One row `file,label,distance,angle` of index.csv: label 0 or 1, distance in [0, 100] m, angle
/// in [-180, 180] deg (both may be empty on a negative, label 0); anything else is a usage error
/// naming the file and line.
row parse_index_row(const std::string& line, const std::string& where) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) f.push_back(cell);
  if (!line.empty() && line.back() == ',') f.push_back("");
  if (f.size() != 4)
    throw usage_error{where + ": expected 4 fields file,label,distance,angle, got " +
                      std::to_string(f.size())};
  row r{f[0], 0, 0, 0};
  if (r.file.empty()) throw usage_error{where + ": empty file name"};
  if (f[1] != "0" && f[1] != "1")
    throw usage_error{where + ": label must be 0 or 1, not '" + f[1] + "'"};
  r.label = f[1] == "1" ? 1 : 0;
  if (r.label == 0 && f[2].empty() && f[3].empty()) {  // a negative scene needs no pose
    r.distance = r.angle = NAN;
    return r;
  }
  if (!parse_csv_number(f[2], r.distance) || r.distance < 0 || r.distance > 100)
    throw usage_error{where + ": distance must be a number of metres in [0, 100], not '" + f[2] +
                      "'"};
  if (!parse_csv_number(f[3], r.angle) || r.angle < -180 || r.angle > 180)
    throw usage_error{where + ": angle must be a number of degrees in [-180, 180], not '" + f[3] +
                      "'"};
  return r;
}

// Dataset layouts read by eval leaf: DATASET_DIR/index.csv with a header line and rows
// `file,label,distance,angle` (label 1 = a door, 0 = a negative scene; file relative to the
// directory); else a doorgeom-synth directory of the door_leaf_3d preset (labels from the frame
// index); else every *.pcd counts as a door with unknown distance and angle.
int run_eval(const std::vector<std::string>& args) {
  CLI::App app{
      "Door-leaf detection rates by distance and angle (the layout of the paper's Table "
      "II) and false positives on negative scenes, over a directory of PCD files",
      "doorgeom eval leaf"};
  doorgeom::tool::init_app(app);
  std::string dir;
  bool progress = false;
  leaf_cli common;
  app.add_option("DATASET_DIR", dir,
                 "index.csv (file,label,distance,angle per row), or a doorgeom-synth "
                 "door_leaf_3d set, or a directory of *.pcd files (each counted as a door)");
  common.add(app);
  app.add_flag("--progress", progress,
               "a progress line on stderr (default: only when stderr is a terminal)");
  if (!doorgeom::tool::parse_args(app, args)) return 0;
  doorgeom::tool::door_leaf_options opt;
  if (!common.options(app, opt)) return 0;
  if (dir.empty()) throw usage_error{"DATASET_DIR is required (see doorgeom eval leaf --help)"};
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw usage_error{"'" + dir + "' is not a directory"};
  std::vector<row> rows;
  const std::string index_path = (fs::path(dir) / "index.csv").string();
  std::ifstream idx(index_path);
  if (idx) {
    std::string line;
    std::getline(idx, line);  // the header line
    std::size_t line_no = 1;
    while (std::getline(idx, line)) {
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty()) continue;
      rows.push_back(parse_index_row(line, index_path + ":" + std::to_string(line_no)));
    }
    if (idx.bad()) throw usage_error{index_path + ": read error"};
    if (rows.empty()) throw usage_error{index_path + ": no rows"};
  } else {
    // A doorgeom-synth directory must be of the door_leaf_3d preset: NNNNNN_cloud.pcd, where
    // the frame index NNNNNN encodes the case (index % 105: 0-83 doors, type = c / 7, position
    // = c % 7; 84-104 negatives). Other directories: every *.pcd counts as a door.
    const fs::path synth_index = fs::path(dir) / "dataset.json";
    const bool leaf3d = fs::exists(synth_index);
    if (leaf3d) {
      const auto doc = doorgeom::tool::read_json_file(synth_index.string());
      const std::string name =
          doc.is_object() && doc.contains("preset") && doc["preset"].is_string()
              ? doc["preset"].get<std::string>()
              : "";
      if (name != "door_leaf_3d")
        throw usage_error{dir + ": a doorgeom-synth set of preset '" + name +
                          "'; eval leaf scores door_leaf_3d sets (or an index.csv)"};
    }
    static const double distances[7] = {0.9, 0.9, 0.9, 1.4, 1.4, 1.4, 2.2};
    static const double angles[7] = {-20, 0, 20, -20, 0, 20, 0};
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() != ".pcd") continue;
      const std::string name = e.path().filename().string();
      if (leaf3d) {
        const unsigned long long k = std::strtoull(name.c_str(), nullptr, 10);
        const unsigned long long c = k % 105;
        const int pos = static_cast<int>(c < 84 ? c % 7 : (c - 84) % 7);
        rows.push_back({name, c < 84 ? 1 : 0, distances[pos], angles[pos]});
      } else {
        rows.push_back({name, 1, NAN, NAN});
      }
    }
    if (rows.empty())
      throw usage_error{dir + ": no .pcd files (a doorgeom-synth set written with --pcd none?)"};
    std::sort(rows.begin(), rows.end(), [](const row& a, const row& b) { return a.file < b.file; });
  }
  for (const auto& r : rows)  // every file first: a missing one stops before any work
    if (!fs::is_regular_file(fs::path(dir) / r.file))
      throw usage_error{(fs::path(dir) / r.file).string() + ": no such file (listed in " +
                        (idx ? index_path : dir) + ")"};
  const auto& params = opt.params;
  doorgeom::door_leaf_workspace ws;
  doorgeom::door_leaf_result res;
  doorgeom::tool::progress_line bar("eval leaf", progress);
  std::map<std::pair<long, long>, std::pair<int, int>> cell;  // (angle, distance cm) -> hit, total
  int neg = 0, fp = 0, hits = 0, pos = 0, unknown = 0, unknown_hits = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    bar.update(i, rows.size());
    const auto& r = rows[i];
    const auto cloud = doorgeom::read_pcd((fs::path(dir) / r.file).string());
    detect(cloud, params, ws, res);
    const bool det = !res.doors.empty();
    if (r.label == 0) {
      ++neg;
      fp += det;
      continue;
    }
    ++pos;
    hits += det;
    if (!std::isfinite(r.distance) || !std::isfinite(r.angle)) {  // no pose: counted apart
      ++unknown;
      unknown_hits += det;
      continue;
    }
    auto& c = cell[{std::lround(r.angle), std::lround(r.distance * 100)}];
    c.first += det;
    ++c.second;
  }
  bar.update(rows.size(), rows.size());
  bar.done();
  std::vector<long> angles, dists;
  for (const auto& kv : cell) {
    angles.push_back(kv.first.first);
    dists.push_back(kv.first.second);
  }
  std::sort(angles.begin(), angles.end());
  angles.erase(std::unique(angles.begin(), angles.end()), angles.end());
  std::sort(dists.begin(), dists.end());
  dists.erase(std::unique(dists.begin(), dists.end()), dists.end());
  std::printf("Angle \\ Distance");
  for (long d : dists) std::printf("\t%.1f", d / 100.0);
  std::printf("\tsum\n");
  for (long a : angles) {
    std::printf("%+ld deg", a);
    int h = 0, t = 0;
    for (long d : dists) {
      auto it = cell.find({a, d});
      if (it == cell.end() || it->second.second == 0) {
        std::printf("\t-");
        continue;
      }
      std::printf("\t%.3f", double(it->second.first) / it->second.second);
      h += it->second.first;
      t += it->second.second;
    }
    std::printf("\t%.3f\n", t ? double(h) / t : 0.0);
  }
  std::printf("sum");
  for (long d : dists) {
    int h = 0, t = 0;
    for (long a : angles) {
      auto it = cell.find({a, d});
      if (it != cell.end()) {
        h += it->second.first;
        t += it->second.second;
      }
    }
    std::printf("\t%.3f", t ? double(h) / t : 0.0);
  }
  std::printf("\t%.3f\n", pos ? double(hits) / pos : 0.0);
  if (unknown > 0)
    std::printf("doors without distance and angle: %d, detected %d (%.3f)\n", unknown, unknown_hits,
                double(unknown_hits) / unknown);
  std::printf("negatives: %d, false positives: %d (threshold %.2f, preset %s)\n", neg, fp,
              params.confidence_threshold, opt.preset.c_str());
  return 0;
}

const doorgeom::tool::register_command reg_detect{
    {"detect leaf",
     "CLOUD.pcd [--json OUT] [--overlay OUT.png] [--preset improved|paper] [--params FILE] "
     "[--dump-params] "
     "[--up X,Y,Z] [--all]",
     "closed door leaves in a PCD cloud (3-D sensor paper), as JSON", run_detect}};
const doorgeom::tool::register_command reg_eval{
    {"eval leaf",
     "DATASET_DIR [--preset improved|paper] [--params FILE] [--dump-params] [--up X,Y,Z] "
     "[--progress]",
     "door-leaf detection rates by distance and angle (the paper's Table II)", run_eval}};

}  // namespace
