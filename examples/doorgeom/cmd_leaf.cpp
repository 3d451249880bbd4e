// SPDX-License-Identifier: BSD-3-Clause
// `doorgeom detect leaf CLOUD.pcd [--json OUT] [--paper|--improved] [--all]`: closed door leaves
// in a PCD point cloud (door-leaf-detection-3d-sensor), printed as JSON.
// `doorgeom eval leaf DATASET_DIR [--paper|--improved]`: detection rates in the layout of the
// paper's Table II over a directory of PCD files.
#include <algorithm>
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

namespace {

using doorgeom::tool::usage_error;

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

std::string vec(const Eigen::Vector3f& p) {
  // Appended piece by piece: GCC 12 in C++20 mode warns falsely (-Wrestrict) on
  // "literal" + std::string&&.
  std::string s = "[";
  s += num(p.x());
  s += ", ";
  s += num(p.y());
  s += ", ";
  s += num(p.z());
  s += "]";
  return s;
}

std::string door_json(const doorgeom::door_leaf& d, const std::string& indent) {
  std::ostringstream o;
  o << indent << "{\n";
  o << indent << "  \"confidence\": " << num(d.confidence) << ",\n";
  o << indent << "  \"width\": " << num(d.width) << ",\n";
  o << indent << "  \"height\": " << num(d.height) << ",\n";
  o << indent << "  \"plane\": [" << num(d.plane.normal.x()) << ", " << num(d.plane.normal.y())
    << ", " << num(d.plane.normal.z()) << ", " << num(d.plane.d) << "],\n";
  o << indent << "  \"corners\": [";
  for (std::size_t k = 0; k < 4; ++k) o << (k ? ", " : "") << vec(d.corners[k]);
  o << "],\n";
  if (d.has_handle) {
    o << indent << "  \"handle\": {\"width\": " << num(d.handle_width)
      << ", \"height\": " << num(d.handle_height) << ", \"floor\": " << num(d.handle_floor)
      << ", \"frame\": " << num(d.handle_frame) << ", \"corners\": [";
    for (std::size_t k = 0; k < 4; ++k) o << (k ? ", " : "") << vec(d.handle_corners[k]);
    o << "]},\n";
  } else {
    o << indent << "  \"handle\": null,\n";
  }
  o << indent << "  \"measured\": {";
  for (std::size_t k = 0; k < 8; ++k)
    o << (k ? ", " : "") << "\"" << doorgeom::door_leaf_measure_names[k]
      << "\": " << num(d.measured[k]);
  o << "},\n";
  o << indent << "  \"ratings\": {";
  for (std::size_t k = 0; k < 8; ++k)
    o << (k ? ", " : "") << "\"" << doorgeom::door_leaf_measure_names[k]
      << "\": " << num(d.ratings[k]);
  o << "}\n" << indent << "}";
  return o.str();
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
  const auto& res = doorgeom::detect_door_leaves(cloud.view(), params, ws);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::ostringstream o;
  o << "{\n  \"file\": \"" << in << "\",\n  \"points\": " << cloud.points.size()
    << ",\n  \"width\": " << cloud.view().width() << ",\n  \"height\": " << cloud.view().height()
    << ",\n  \"downsampled\": " << res.downsampled_points << ",\n  \"regions\": " << res.regions
    << ",\n  \"milliseconds\": " << num(ms)
    << ",\n  \"threshold\": " << num(params.confidence_threshold) << ",\n  \"doors\": [\n";
  const auto& list = all ? res.candidates : res.doors;
  for (std::size_t k = 0; k < list.size(); ++k)
    o << door_json(list[k], "    ") << (k + 1 < list.size() ? ",\n" : "\n");
  o << "  ]\n}\n";
  if (json_out.empty()) {
    std::fputs(o.str().c_str(), stdout);
  } else {
    std::ofstream f(json_out);
    if (!f) throw usage_error{"cannot write '" + json_out + "'"};
    f << o.str();
    std::printf("%zu door(s) -> %s\n", res.doors.size(), json_out.c_str());
  }
  return 0;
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
  struct row {
    std::string file;
    int label;
    double distance, angle;
  };
  std::vector<row> rows;
  std::ifstream idx(fs::path(dir) / "index.csv");
  if (idx) {
    std::string line;
    std::getline(idx, line);
    while (std::getline(idx, line)) {
      if (line.empty()) continue;
      std::stringstream ss(line);
      std::string f, l, d, a;
      std::getline(ss, f, ',');
      std::getline(ss, l, ',');
      std::getline(ss, d, ',');
      std::getline(ss, a, ',');
      rows.push_back({f, std::atoi(l.c_str()), std::atof(d.c_str()), std::atof(a.c_str())});
    }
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
  std::map<std::pair<long, long>, std::pair<int, int>> cell;  // (angle, distance cm) -> hit, total
  int neg = 0, fp = 0, hits = 0, pos = 0;
  for (const auto& r : rows) {
    const auto cloud = doorgeom::read_pcd((fs::path(dir) / r.file).string());
    const bool det = !doorgeom::detect_door_leaves(cloud.view(), params, ws).doors.empty();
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
