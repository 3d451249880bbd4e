// SPDX-License-Identifier: BSD-3-Clause
// `doorgeom detect leaf CLOUD.pcd [--json OUT] [--paper|--improved] [--all]`: closed door leaves
// in a PCD point cloud (door-leaf-detection-3d-sensor), printed as JSON.
// `doorgeom eval leaf DATASET_DIR [--paper|--improved]`: detection rates in the layout of the
// paper's Table II over a directory of PCD files.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <doorgeom/detect/door_leaf_detector.hpp>
#include <doorgeom/io/pcd_read.hpp>

#include "cli.hpp"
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

doorgeom::door_leaf_params preset(const std::vector<std::string>& args) {
  bool paper = false;
  for (const auto& a : args) paper = paper || a == "--paper";
  return paper ? doorgeom::door_leaf_params::paper() : doorgeom::door_leaf_params{};
}

int run_detect(const std::vector<std::string>& args) {
  std::string in, json_out;
  bool all = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") {
      if (i + 1 >= args.size()) throw usage_error{"--json needs a file name"};
      json_out = args[++i];
    } else if (args[i] == "--all") {
      all = true;
    } else if (args[i] == "--paper" || args[i] == "--improved") {
    } else if (in.empty()) {
      in = args[i];
    } else {
      throw usage_error{"unexpected argument '" + args[i] + "'"};
    }
  }
  if (in.empty()) throw usage_error{"detect leaf needs a PCD file"};
  const doorgeom::point_cloud cloud = doorgeom::read_pcd(in);
  const auto params = preset(args);
  doorgeom::door_leaf_workspace ws;
  const auto t0 = std::chrono::steady_clock::now();
  doorgeom::door_leaf_result res;
  doorgeom::detect_door_leaves(cloud.view(), params, ws, res);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  json o;
  o["file"] = in;  // escaped by the writer: any path is valid JSON
  o["points"] = cloud.points.size();
  o["width"] = cloud.view().width();
  o["height"] = cloud.view().height();
  o["downsampled"] = res.downsampled_points;
  o["regions"] = res.regions;
  o["milliseconds"] = num(ms);
  o["threshold"] = num(params.confidence_threshold);
  o["doors"] = json::array();
  for (const auto& d : all ? res.candidates : res.doors) o["doors"].push_back(door_json(d));
  const std::string text = doorgeom::tool::dump_json(o, 2);
  if (json_out.empty()) {
    doorgeom::tool::write_stdout(text);
  } else {
    doorgeom::tool::write_file_atomically(json_out, text);
    std::printf("%zu door(s) -> %s\n", res.doors.size(), json_out.c_str());
  }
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
  std::string dir;
  for (const auto& a : args)
    if (a != "--paper" && a != "--improved") dir = a;
  if (dir.empty()) throw usage_error{"eval leaf needs a dataset directory"};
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
  } else {
    // A doorgeom-synth directory of the door_leaf_3d preset: NNNNNN_cloud.pcd, where the frame
    // index NNNNNN encodes the case (index % 105: 0-83 doors, type = c / 7, position = c % 7;
    // 84-104 negatives). Other directories: every *.pcd counts as a door.
    bool leaf3d = false;
    {
      std::ifstream js(fs::path(dir) / "dataset.json");
      std::stringstream buf;
      buf << js.rdbuf();
      leaf3d = buf.str().find("\"door_leaf_3d\"") != std::string::npos;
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
    std::sort(rows.begin(), rows.end(), [](const row& a, const row& b) { return a.file < b.file; });
  }
  const auto params = preset(args);
  doorgeom::door_leaf_workspace ws;
  doorgeom::door_leaf_result res;
  std::map<std::pair<long, long>, std::pair<int, int>> cell;  // (angle, distance cm) -> hit, total
  int neg = 0, fp = 0, hits = 0, pos = 0;
  for (const auto& r : rows) {
    const auto cloud = doorgeom::read_pcd((fs::path(dir) / r.file).string());
    doorgeom::detect_door_leaves(cloud.view(), params, ws, res);
    const bool det = !res.doors.empty();
    if (r.label == 0) {
      ++neg;
      fp += det;
      continue;
    }
    ++pos;
    hits += det;
    auto& c = cell[{std::lround(r.angle), std::lround(r.distance * 100)}];
    c.first += det;
    ++c.second;
  }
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
  std::printf("negatives: %d, false positives: %d (threshold %.2f)\n", neg, fp,
              params.confidence_threshold);
  return 0;
}

const doorgeom::tool::register_command reg_detect{
    {"detect leaf", "CLOUD.pcd [--json OUT] [--paper|--improved] [--all]",
     "closed door leaves in a PCD cloud (3-D sensor paper), as JSON", run_detect}};
const doorgeom::tool::register_command reg_eval{
    {"eval leaf", "DATASET_DIR [--paper|--improved]",
     "door-leaf detection rates by distance and angle (the paper's Table II)", run_eval}};

}  // namespace
