// SPDX-License-Identifier: BSD-3-Clause
// Doors and drawers taught by demonstration (teaching-doors-drawers-ddd, docs/articulation.md):
//   doorgeom teach SEQUENCE_DIR [--json MODEL.json] [--preset paper|improved]
//     SEQUENCE_DIR holds NNNNNN_depth.(pfm|png) frames of a static camera (name order),
//     camera.json ({"width", "height", "fx", "fy", "cx", "cy"}) and optional NNNNNN_mask.png
//     (non-zero = ignore, e.g. the demonstrating person).
//   doorgeom state MODEL.json DEPTH.(pfm|png) --camera camera.json [--mask M.png] [--json OUT]
//   doorgeom fit articulation TRACK.log [--json OUT]   (one "x y z" point per line)
//   doorgeom eval teach DATASET_DIR [--preset paper|improved] [--json OUT]
//     on a doorgeom-synth `demonstration` or `demonstration_people` dataset (its NNNNNN_mask.png
//     are used where present): zero-state front-face IoU, axis errors, the share of states within
//     5 deg / 5 cm (taught Theta* and DDD-SE on every frame).
// teach, state and eval teach take `--params FILE` and `--dump-params` (teach_options.hpp,
// docs/cli.md); eval teach also `--progress`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <doorgeom/articulation/fit.hpp>
#include <doorgeom/articulation/state.hpp>
#include <doorgeom/articulation/teach.hpp>
#include <doorgeom/core/polygon.hpp>

#include "cli.hpp"
#include "depth_io.hpp"
#include "image_io.hpp"
#include "json.hpp"
#include "output_file.hpp"
#include "synth_dataset.hpp"
#include "teach_options.hpp"

namespace doorgeom::tool {
namespace {

namespace fs = std::filesystem;

double number(const json& o, const char* key, const std::string& where) {
  if (!o.is_object() || !o.contains(key) || !o[key].is_number())
    throw usage_error{where + ": \"" + key + "\" must be a number"};
  return o[key].get<double>();
}

/// A camera {"width", "height", "fx", "fy", "cx", "cy"} (camera.json, a truth's depth_camera).
pinhole_camerad camera_from(const json& j, const std::string& path) {
  pinhole_camerad c;
  c.width = static_cast<int>(number(j, "width", path));
  c.height = static_cast<int>(number(j, "height", path));
  c.fx = number(j, "fx", path);
  c.fy = number(j, "fy", path);
  c.cx = number(j, "cx", path);
  c.cy = number(j, "cy", path);
  c.validate();
  return c;
}

pinhole_camerad read_camera(const std::string& path) {
  if (!fs::exists(path)) throw usage_error{path + ": missing (camera.json is required)"};
  return camera_from(read_json_file(path), path);
}

image<float> load_depth(const std::string& path) {
  image<float> d;
  std::string error;
  if (!read_depth(path, d, error)) throw usage_error{error};
  return d;
}

image<std::uint8_t> load_mask(const std::string& path) {
  loaded_image li;
  std::string error;
  if (!read_image(path, li, error)) throw usage_error{error};
  return to_gray8(li);
}

json pose_json(const Eigen::Isometry3d& T) {
  json a = json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.push_back(T.matrix()(r, c));
  return a;
}

json model_json(const teach_result& t) {
  json j;
  j["schema"] = "doorgeom.part_model.v1";
  j["found"] = t.found;
  if (!t.found) return j;
  j["type"] = to_string(t.model.type);
  j["T_camera_joint"] = pose_json(t.model.T_camera_joint);
  j["size"] = {t.model.size.x(), t.model.size.y(), t.model.size.z()};
  j["r"] = {t.model.r.x(), t.model.r.y()};
  j["o"] = t.model.o;
  json s = json::array();
  for (const auto& x : t.states) s.push_back({{"frame", x.frame}, {"state", x.state}});
  j["states"] = s;
  j["cost"] = t.cost;
  return j;
}

part_model parse_model(const json& j, const std::string& where) {
  if (j.is_object() && j.contains("schema") && j["schema"] != "doorgeom.part_model.v1")
    throw usage_error{where + ": schema " + j["schema"].dump() +
                      ", expected doorgeom.part_model.v1 (a model from doorgeom teach)"};
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    throw usage_error{where + ": \"type\" must be \"door\" or \"drawer\""};
  part_model m;
  const std::string type = j["type"];
  if (type != "door" && type != "drawer")
    throw usage_error{where + ": \"type\" must be \"door\" or \"drawer\""};
  m.type = type == "door" ? part_type::door : part_type::drawer;
  auto arr = [&](const char* key, std::size_t n) {
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != n)
      throw usage_error{where + ": \"" + key + "\" must be an array of " + std::to_string(n) +
                        " numbers"};
    std::vector<double> v;
    for (const auto& x : j[key]) {
      if (!x.is_number()) throw usage_error{where + ": \"" + key + "\" must hold numbers"};
      v.push_back(x.get<double>());
    }
    return v;
  };
  const auto T = arr("T_camera_joint", 16);
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = T[static_cast<std::size_t>(4 * r + c)];
  m.T_camera_joint.matrix() = M;
  const auto s = arr("size", 3), r = arr("r", 2);
  m.size = Eigen::Vector3d(s[0], s[1], s[2]);
  m.r = Eigen::Vector2d(r[0], r[1]);
  m.o = static_cast<int>(number(j, "o", where));
  m.validate();
  return m;
}

/// The options the teaching commands share: --preset, --params, --dump-params.
struct teach_cli {
  std::string preset = "improved", params_path;
  bool dump_params = false;

  void add(CLI::App& app) {
    app.add_option("--preset", preset, preset_help());
    app.add_option("--params", params_path,
                   "parameter file (JSON, schema doorgeom.teach_params.v1; docs/cli.md): its "
                   "preset, then each key overrides one field");
    app.add_flag("--dump-params", dump_params,
                 "print the effective parameters as a --params file and exit (no input needed)");
  }

  /// The effective options; prints them and returns false for --dump-params.
  bool options(const CLI::App& app, teach_options& o) const {
    o = teach_options_from(preset, app.count("--preset") > 0, params_path);
    if (!dump_params) return true;
    write_stdout(dump_json(teach_options_json(o), 2));
    return false;
  }
};

/// A sequence directory: frames (pfm preferred over png of the same number), masks, camera.
struct sequence {
  pinhole_camerad camera;
  std::vector<std::size_t> numbers;
  std::vector<image<float>> depth;
  std::vector<image<std::uint8_t>> masks;
  std::vector<depth_frame> views() const {
    std::vector<depth_frame> v(depth.size());
    for (std::size_t k = 0; k < depth.size(); ++k) {
      v[k].depth = depth[k].view();
      if (!masks[k].empty()) v[k].mask = masks[k].view();
    }
    return v;
  }
};

sequence read_sequence(const std::string& dir) {
  if (!fs::is_directory(dir)) throw usage_error{dir + ": not a directory"};
  sequence s;
  s.camera = read_camera((fs::path(dir) / "camera.json").string());
  std::map<std::size_t, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    // NNNNNN_depth.pfm or NNNNNN_depth.png: digits, then the suffix
    const std::string name = e.path().filename().string();
    const std::size_t digits = name.find_first_not_of("0123456789");
    if (digits == 0 || digits == std::string::npos || digits > 18) continue;
    const std::string rest = name.substr(digits);
    if (rest != "_depth.pfm" && rest != "_depth.png") continue;
    const std::size_t k = std::stoul(name.substr(0, digits));
    if (!files.count(k) || rest == "_depth.pfm") files[k] = e.path().string();
  }
  if (files.size() < 3)
    throw usage_error{dir + ": needs at least 3 NNNNNN_depth.(pfm|png) frames, found " +
                      std::to_string(files.size())};
  for (const auto& [k, path] : files) {
    s.numbers.push_back(k);
    s.depth.push_back(load_depth(path));
    if (s.depth.back().width() != s.depth.front().width() ||
        s.depth.back().height() != s.depth.front().height())
      throw usage_error{path + ": frames of different sizes"};
    char name[64];
    std::snprintf(name, sizeof name, "%06zu_mask.png", k);
    const fs::path mp = fs::path(dir) / name;
    s.masks.push_back(fs::exists(mp) ? load_mask(mp.string()) : image<std::uint8_t>());
    if (!s.masks.back().empty() && (s.masks.back().width() != s.depth.back().width() ||
                                    s.masks.back().height() != s.depth.back().height()))
      throw usage_error{mp.string() + ": mask size differs from the depth image"};
  }
  if (s.depth.front().width() != s.camera.width || s.depth.front().height() != s.camera.height)
    throw usage_error{dir + "/camera.json: size differs from the depth frames"};
  return s;
}

void write_json(const std::string& path, const json& j) {
  if (path.empty()) return;
  write_file_atomically(path, dump_json(j, 2));
}

// ---------------------------------------------------------------- teach
int run_teach(const std::vector<std::string>& args) {
  std::string dir, out;
  teach_cli common;
  CLI::App app{"Teach a door or drawer model from a demonstration (teaching-doors-drawers-ddd)",
               "doorgeom teach"};
  init_app(app);
  app.add_option("SEQUENCE_DIR", dir, "NNNNNN_depth.(pfm|png), camera.json, NNNNNN_mask.png");
  app.add_option("--json", out, "write the model here");
  common.add(app);
  if (!parse_args(app, args)) return 0;
  teach_options opt;
  if (!common.options(app, opt)) return 0;
  if (dir.empty()) throw usage_error{"SEQUENCE_DIR is required (see doorgeom teach --help)"};
  const teach_params& params = opt.teach;
  const sequence s = read_sequence(dir);
  teach_result t = teach_from_demonstration(s.views(), s.camera, params);
  for (auto& st : t.states) st.frame = s.numbers[st.frame];
  const json j = model_json(t);
  write_json(out, j);
  if (!t.found) {
    std::printf(
        "no hypothesis (%zu frames, %zu moving part hypotheses, %zu door/drawer hypotheses)\n",
        s.depth.size(), t.mphs, t.hypotheses);
    return 0;
  }
  std::printf("%s, size %.3f x %.3f x %.3f m, r (%.3f, %.3f), o %d, %zu states, cost %.4f\n",
              to_string(t.model.type), t.model.size.x(), t.model.size.y(), t.model.size.z(),
              t.model.r.x(), t.model.r.y(), t.model.o, t.states.size(), t.cost);
  if (out.empty()) write_stdout(dump_json(j, 2));
  return 0;
}

// ---------------------------------------------------------------- state
int run_state(const std::vector<std::string>& args) {
  std::string model_path, depth_path, camera_path, mask_path, out;
  teach_cli common;
  CLI::App app{"State of a taught door or drawer from one depth image (DDD-SE)", "doorgeom state"};
  init_app(app);
  app.add_option("MODEL", model_path, "model JSON from doorgeom teach");
  app.add_option("DEPTH", depth_path, "depth image (.pfm metres or 16-bit .png mm)");
  app.add_option("--camera", camera_path, "camera.json (required)");
  app.add_option("--mask", mask_path, "mask PNG (non-zero = ignore)");
  app.add_option("--json", out, "write {\"state\", \"cost\"} here");
  common.add(app);
  if (!parse_args(app, args)) return 0;
  teach_options opt;
  if (!common.options(app, opt)) return 0;
  if (model_path.empty() || depth_path.empty())
    throw usage_error{"MODEL and DEPTH are required (see doorgeom state --help)"};
  if (camera_path.empty()) throw usage_error{"--camera is required (see doorgeom state --help)"};
  const state_params& params = opt.state;
  const part_model m = parse_model(read_json_file(model_path), model_path);
  const pinhole_camerad cam = read_camera(camera_path);
  const image<float> d = load_depth(depth_path);
  if (d.width() != cam.width || d.height() != cam.height)
    throw usage_error{depth_path + ": size differs from " + camera_path};
  image<std::uint8_t> mask;
  depth_frame f;
  f.depth = d.view();
  if (!mask_path.empty()) {
    mask = load_mask(mask_path);
    f.mask = mask.view();
  }
  const state_result r = estimate_state(m, f, cam, params);
  json j;
  j["schema"] = "doorgeom.part_state.v1";
  j["found"] = r.found;
  j["state"] = r.found ? json(r.state) : json(nullptr);
  j["cost"] = r.cost;
  j["aligned"] = r.aligned;
  write_json(out, j);
  std::printf("%s\n", j.dump().c_str());
  return 0;
}

// ---------------------------------------------------------------- fit articulation
int run_fit(const std::vector<std::string>& args) {
  std::string track, out;
  CLI::App app{"Rigid, prismatic or revolute joint of a tracked point (least squares, BIC)",
               "doorgeom fit articulation"};
  init_app(app);
  app.add_option("TRACK", track, "one \"x y z\" point per line (metres)")->required();
  app.add_option("--json", out, "write the fit here");
  if (!parse_args(app, args)) return 0;
  std::ifstream f(track);
  if (!f) throw usage_error{track + ": cannot read"};
  std::vector<Eigen::Vector3d> q;
  std::string line;
  std::size_t no = 0;
  while (std::getline(f, line)) {
    ++no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream ss(line);
    double x, y, z;
    if (!(ss >> x >> y >> z))
      throw usage_error{track + ":" + std::to_string(no) + ": expected \"x y z\""};
    q.emplace_back(x, y, z);
  }
  const fit_articulation_result r = fit_articulation(q);
  if (!r.found) throw usage_error{track + ": needs at least 3 points"};
  json j;
  j["schema"] = "doorgeom.articulation_fit.v1";
  j["model"] = to_string(r.best.kind);
  if (r.best.kind == joint_kind::rigid)
    j["axis"] = nullptr;
  else
    j["axis"] = {{"point", {r.best.point.x(), r.best.point.y(), r.best.point.z()}},
                 {"direction", {r.best.direction.x(), r.best.direction.y(), r.best.direction.z()}}};
  j["radius_m"] = r.best.kind == joint_kind::revolute ? json(r.best.radius_m) : json(nullptr);
  j["range"] = r.best.range;
  j["rms_m"] = r.best.rms_m;
  j["points"] = q.size();
  j["bic"] = {{"rigid", r.rigid.bic},
              {"prismatic", r.prismatic.found ? json(r.prismatic.bic) : json(nullptr)},
              {"revolute", r.revolute.found ? json(r.revolute.bic) : json(nullptr)}};
  write_json(out, j);
  std::printf("%s\n", j.dump().c_str());
  return 0;
}

// ---------------------------------------------------------------- eval teach
struct truth_part {
  bool found = false;
  part_model model;            ///< zero state
  std::vector<double> states;  ///< per frame
  std::string name;
};

Eigen::Isometry3d pose_from(const json& a) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = a.at(static_cast<std::size_t>(4 * r + c)).get<double>();
  Eigen::Isometry3d T;
  T.matrix() = M;
  return T;
}

/// The moving part of a demonstration from its per-frame truth files.
truth_part moving_truth(const std::vector<json>& truth) {
  truth_part t;
  const json& first = truth.front();
  const json& last = truth.back();
  const std::size_t n = truth.size();
  std::vector<Eigen::Isometry3d> panels(n);
  bool revolute = true;
  if (!first.at("parts").empty()) {
    std::size_t best = 0;
    double most = -1;
    for (std::size_t i = 0; i < first.at("parts").size(); ++i) {
      const double d = std::abs(last.at("parts").at(i).at("state").get<double>() -
                                first.at("parts").at(i).at("state").get<double>());
      if (d > most) {
        most = d;
        best = i;
      }
    }
    const json& p0 = first.at("parts").at(best);
    revolute = p0.at("joint") == "revolute";
    t.name = p0.at("furniture").get<std::string>() + (revolute ? " door" : " drawer");
    t.model.T_camera_joint = pose_from(p0.at("T_camera_joint"));
    t.model.size = Eigen::Vector3d(p0.at("size").at(0), p0.at("size").at(1), p0.at("size").at(2));
    for (std::size_t k = 0; k < n; ++k) {
      panels[k] = pose_from(truth[k].at("parts").at(best).at("T_camera_panel"));
      t.states.push_back(truth[k].at("parts").at(best).at("state").get<double>());
    }
  } else if (!first.at("doors").empty() && !first.at("doors").at(0).at("leaf_box").is_null()) {
    const json& d0 = first.at("doors").at(0);
    t.name = "room door";
    const Eigen::Isometry3d B = pose_from(d0.at("leaf_box").at("T_camera_box"));
    t.model.size =
        Eigen::Vector3d(d0.at("leaf_box").at("size").at(0), d0.at("leaf_box").at("size").at(1),
                        d0.at("leaf_box").at("size").at(2));
    Eigen::Vector3d a(d0.at("joint_axis").at("point").at(0), d0.at("joint_axis").at("point").at(1),
                      d0.at("joint_axis").at("point").at(2));
    Eigen::Vector3d z(d0.at("joint_axis").at("direction").at(0),
                      d0.at("joint_axis").at("direction").at(1),
                      d0.at("joint_axis").at("direction").at(2));
    z.normalize();
    Eigen::Vector3d x = B.linear().col(0);
    if (x.dot(B.translation()) > 0) x = -x;  // towards the camera
    x = (x - x.dot(z) * z).normalized();
    Eigen::Matrix3d R;
    R.col(0) = x;
    R.col(1) = z.cross(x);
    R.col(2) = z;
    t.model.T_camera_joint.linear() = R;
    t.model.T_camera_joint.translation() = a + z.dot(B.translation() - a) * z;
    for (std::size_t k = 0; k < n; ++k) {
      panels[k] = pose_from(truth[k].at("doors").at(0).at("leaf_box").at("T_camera_box"));
      Eigen::Matrix3d Rk = panels[k].linear();
      if (Rk.col(0).dot(panels[k].translation()) > 0) {
        Rk.col(0) = -Rk.col(0);
        Rk.col(1) = -Rk.col(1);
      }
      panels[k].linear() = Rk;
    }
  } else {
    return t;
  }
  t.found = true;
  t.model.type = revolute ? part_type::door : part_type::drawer;
  // orient z up in the camera (-y), x towards the camera; states about that z
  Eigen::Matrix3d R = t.model.T_camera_joint.linear();
  if (R.col(2).y() > 0) {
    R.col(2) = -R.col(2);
    R.col(1) = -R.col(1);
  }
  if (!revolute && R.col(0).dot(t.model.T_camera_joint.translation()) > 0) {
    R.col(0) = -R.col(0);
    R.col(1) = -R.col(1);
  }
  t.model.T_camera_joint.linear() = R;
  const Eigen::Isometry3d A_C = t.model.T_camera_joint.inverse();
  const Eigen::Vector3d c0 = A_C * panels[0].translation();
  t.model.r = revolute ? Eigen::Vector2d(c0.x(), c0.y()) : Eigen::Vector2d::Zero();
  if (revolute) {
    t.states.clear();
    const Eigen::Vector3d x0 = R.col(0), z = R.col(2);
    for (std::size_t k = 0; k < n; ++k) {
      Eigen::Vector3d xk = panels[k].linear().col(0);
      if (xk.dot(x0) < -0.99) xk = -xk;
      xk = (xk - xk.dot(z) * z).normalized();
      t.states.push_back(std::atan2(x0.cross(xk).dot(z), x0.dot(xk)));
    }
    double sum = 0;
    for (double s : t.states) sum += s;
    t.model.o = sum < 0 ? -1 : 1;
  }
  return t;
}

double front_iou(const part_model& a, const part_model& b, const pinhole_camerad& cam) {
  auto quad = [&](const part_model& m) {
    polygon<double> p;
    for (const auto& q : front_face_corners(m, 0.0)) {
      const Eigen::Vector3d v = q.z() < 0.05 ? Eigen::Vector3d(q.x(), q.y(), 0.05) : q;
      p.push_back(vec2<double>(cam.fx * v.x() / v.z() + cam.cx, cam.fy * v.y() / v.z() + cam.cy));
    }
    return convex_hull(p);
  };
  const polygon<double> p = quad(a), q = quad(b);
  const double i = area(intersect_convex(p, q));
  const double u = area(p) + area(q) - i;
  return u > 0 ? i / u : 0.0;
}

int run_eval_teach(const std::vector<std::string>& args) {
  std::string dir, out;
  teach_cli common;
  CLI::App app{"Score doorgeom teach and state on a doorgeom-synth demonstration dataset",
               "doorgeom eval teach"};
  init_app(app);
  app.add_option("DATASET_DIR", dir,
                 "doorgeom-synth --preset demonstration (or demonstration_people) output");
  common.add(app);
  app.add_option("--json", out, "write per-sequence figures here");
  bool debug = false, progress = false;
  int only = -1;
  app.add_flag("--debug", debug, "print the moving part hypotheses and the chosen model");
  app.add_option("--sequence", only, "score only this sequence number (-1: all)");
  app.add_flag("--progress", progress,
               "a progress line on stderr (default: only when stderr is a terminal)");
  if (!parse_args(app, args)) return 0;
  teach_options opt;
  if (!common.options(app, opt)) return 0;
  if (dir.empty()) throw usage_error{"DATASET_DIR is required (see doorgeom eval teach --help)"};
  const std::string& preset = opt.preset;
  const teach_params& tp = opt.teach;
  const state_params& sp = opt.state;
  const synth_dataset ds =
      read_synth_dataset(dir, "eval teach", {"demonstration", "demonstration_people"});
  // Every frame's files first (a missing one stops before any work), then the sequences from
  // the truths' "sequence".
  struct teach_frame {
    std::string depth, mask, truth_path;
    json truth;
  };
  std::vector<teach_frame> listed;
  for (const std::string& name : ds.frames) {
    const std::string mask = dir + "/" + name + "_mask.png";
    listed.push_back({frame_file(ds, name, {"_depth.pfm", "_depth.png"}),
                      is_regular_file(mask) ? mask : std::string(),
                      frame_file(ds, name, {"_truth.json"}), json()});
  }
  std::map<int, std::vector<teach_frame>> by_seq;
  for (teach_frame& f : listed) {
    f.truth = read_json_file(f.truth_path);
    const auto seq = f.truth.is_object() ? f.truth.find("sequence") : f.truth.end();
    if (seq == f.truth.end() || !seq->is_number_integer())
      throw usage_error{f.truth_path +
                        ": not a demonstration truth file (no integer \"sequence\")"};
    const auto cam = f.truth.find("depth_camera");
    if (cam == f.truth.end() || !cam->is_object())
      throw usage_error{f.truth_path + ": not a demonstration truth file (no \"depth_camera\")"};
    for (const char* key : {"parts", "doors"})
      if (!f.truth.contains(key) || !f.truth[key].is_array())
        throw usage_error{f.truth_path + ": not a demonstration truth file (\"" + key +
                          "\" must be an array)"};
    by_seq[seq->get<int>()].push_back(std::move(f));
  }
  std::size_t frames_total = 0, frames_done = 0;
  for (const auto& [sq, frames] : by_seq)
    if (only < 0 || sq == only) frames_total += frames.size();
  progress_line bar("eval teach", progress);
  const double tol_door = 5.0 * M_PI / 180.0, tol_drawer = 0.05;
  json rows = json::array();
  double iou_sum = 0, teach_ms = 0, state_ms = 0;
  std::size_t nseq = 0, type_ok = 0, se_ok = 0, se_n = 0, th_ok = 0, th_n = 0, state_calls = 0;
  std::printf("preset %s\n%-4s %-22s %-7s %-7s %6s %8s %8s %9s %9s\n", preset.c_str(), "seq",
              "part", "truth", "taught", "IoU", "axis_deg", "axis_cm", "teach_ok", "state_ok");
  std::fflush(stdout);
  for (auto& [sq, frames] : by_seq) {
    if (only >= 0 && sq != only) continue;
    bar.update(frames_done, frames_total);
    frames_done += frames.size();
    std::vector<json> truth;
    sequence s;
    s.camera = camera_from(frames.front().truth["depth_camera"],
                           frames.front().truth_path + ": depth_camera");
    for (const teach_frame& f : frames) {
      s.depth.push_back(load_depth(f.depth));
      if (s.depth.back().width() != s.camera.width || s.depth.back().height() != s.camera.height)
        throw usage_error{f.depth + ": size differs from the truth's depth_camera"};
      s.masks.push_back(f.mask.empty() ? image<std::uint8_t>{} : load_mask(f.mask));
      if (!s.masks.back().empty() &&
          (s.masks.back().width() != s.camera.width || s.masks.back().height() != s.camera.height))
        throw usage_error{f.mask + ": mask size differs from the depth image"};
      s.numbers.push_back(s.numbers.size());
      truth.push_back(f.truth);
    }
    truth_part tr;
    try {
      tr = moving_truth(truth);
    } catch (const json::exception& e) {  // a part or door of another shape
      throw usage_error{frames.front().truth_path + ": not a demonstration truth file (" +
                        e.what() + ")"};
    }
    if (!tr.found) continue;
    const auto views = s.views();
    const auto t0 = std::chrono::steady_clock::now();
    const teach_result t = teach_from_demonstration(views, s.camera, tp);
    const auto t1 = std::chrono::steady_clock::now();
    teach_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    if (debug) {
      const moving_parts_result mp = extract_moving_parts(views, s.camera, tp.moving);
      for (const auto& h : mp.hypotheses) {
        const Eigen::Vector3d c = h.T_camera_panel.translation(),
                              x = h.T_camera_panel.linear().col(0);
        std::printf(
            "  mph k=%2zu c=(%.3f %.3f %.3f) x=(%.3f %.3f %.3f) s=(%.3f %.3f) n=%zu d=%.3f "
            "truth=%.3f\n",
            h.frame, c.x(), c.y(), c.z(), x.x(), x.y(), x.z(), h.size.y(), h.size.z(), h.support,
            h.displacement.norm(), tr.states[h.frame]);
      }
      const integrate_result ir = integrate_hypotheses(mp.hypotheses, tp.integration);
      std::printf("  %zu hypotheses, %zu z clusters, %zu axis clusters\n", ir.hypotheses.size(),
                  ir.z_clusters, ir.axis_clusters);
      for (const auto& H : ir.hypotheses) {
        sequence_cost sc;
        sequence_cost_workspace sw;
        evaluate_sequence(H, views, s.camera, tp.cost, sw, sc);
        const Eigen::Vector3d a = H.model.T_camera_joint.translation();
        std::printf(
            "   H %s o=(%.3f %.3f %.3f) s=(%.3f %.3f) r=(%.3f %.3f) n=%zu psi_sigma=%.4f "
            "chosen=%zu\n",
            to_string(H.model.type), a.x(), a.y(), a.z(), H.model.size.y(), H.model.size.z(),
            H.model.r.x(), H.model.r.y(), H.states.size(), sc.best.cost, sc.best.chosen.size());
      }
      const Eigen::Vector3d o = tr.model.T_camera_joint.translation();
      std::printf(
          "  truth: o=(%.3f %.3f %.3f) z=(%.3f %.3f %.3f) s=(%.3f %.3f) r=(%.3f %.3f) o=%d\n",
          o.x(), o.y(), o.z(), tr.model.T_camera_joint.linear()(0, 2),
          tr.model.T_camera_joint.linear()(1, 2), tr.model.T_camera_joint.linear()(2, 2),
          tr.model.size.y(), tr.model.size.z(), tr.model.r.x(), tr.model.r.y(), tr.model.o);
      if (t.found) {
        const Eigen::Vector3d a = t.model.T_camera_joint.translation();
        std::printf(
            "  model: o=(%.3f %.3f %.3f) z=(%.3f %.3f %.3f) s=(%.3f %.3f) r=(%.3f %.3f) o=%d "
            "cost=%.4f\n",
            a.x(), a.y(), a.z(), t.model.T_camera_joint.linear()(0, 2),
            t.model.T_camera_joint.linear()(1, 2), t.model.T_camera_joint.linear()(2, 2),
            t.model.size.y(), t.model.size.z(), t.model.r.x(), t.model.r.y(), t.model.o, t.cost);
        for (const auto& st : t.states)
          std::printf("    k=%zu state=%.3f truth=%.3f\n", st.frame, st.state, tr.states[st.frame]);
      }
    }
    ++nseq;
    json row;
    row["sequence"] = sq;
    row["part"] = tr.name;
    row["truth_type"] = to_string(tr.model.type);
    row["found"] = t.found;
    // No model: IoU 0, no axis errors (null in the JSON, "-" in the table).
    double iou = 0, axis_deg = std::numeric_limits<double>::quiet_NaN(), axis_m = axis_deg;
    std::size_t tok = 0, sok = 0;
    const bool door = tr.model.type == part_type::door;
    const double tol = door ? tol_door : tol_drawer;
    if (t.found) {
      row["type"] = to_string(t.model.type);
      if (t.model.type == tr.model.type) ++type_ok;
      iou = front_iou(t.model, tr.model, s.camera);
      const Eigen::Matrix3d Rm = t.model.T_camera_joint.linear(),
                            Rt = tr.model.T_camera_joint.linear();
      const int col = door ? 2 : 0;
      const double c = std::abs(Rm.col(col).dot(Rt.col(col)));
      axis_deg = std::acos(std::min(1.0, c)) * 180.0 / M_PI;
      const Eigen::Vector3d pm = t.model.T_camera_joint.translation(),
                            pt = tr.model.T_camera_joint.translation();
      if (door) {
        const Eigen::Vector3d z = Rt.col(2), d = pm - pt;
        axis_m = (d - d.dot(z) * z).norm();
      } else {
        axis_m =
            (T_camera_panel(t.model, 0).translation() - T_camera_panel(tr.model, 0).translation())
                .norm();
      }
      const double sign = door && Rm.col(2).dot(Rt.col(2)) < 0 ? -1.0 : 1.0;
      for (const auto& st : t.states)
        if (std::abs(sign * st.state - tr.states[st.frame]) <= tol) ++tok;
      if (t.model.type == tr.model.type) {
        state_workspace ws;
        state_result r;
        for (std::size_t k = 0; k < views.size(); ++k) {
          const auto a = std::chrono::steady_clock::now();
          estimate_state(t.model, views[k], s.camera, sp, ws, r);
          state_ms +=
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a)
                  .count();
          ++state_calls;
          if (r.found && std::abs(sign * r.state - tr.states[k]) <= tol) ++sok;
          if (debug)
            std::printf("    SE k=%zu state=%.3f truth=%.3f cost=%.3f aligned=%d hyps=%zu\n", k,
                        r.state, tr.states[k], r.cost, int(r.aligned), r.hypotheses);
        }
      }
    } else {
      row["type"] = nullptr;
    }
    iou_sum += iou;
    th_ok += tok;
    th_n += views.size();
    se_ok += sok;
    se_n += views.size();
    row["iou"] = iou;
    row["axis_direction_deg"] = t.found ? json(axis_deg) : json(nullptr);
    row["axis_position_m"] = t.found ? json(axis_m) : json(nullptr);
    row["teach_states_ok"] = tok;
    row["state_ok"] = sok;
    row["frames"] = views.size();
    rows.push_back(row);
    bar.done();
    char axis[40] = "       -        -";
    if (t.found) std::snprintf(axis, sizeof axis, "%8.2f %8.1f", axis_deg, axis_m * 100);
    std::printf("%-4d %-22s %-7s %-7s %6.3f %s %5zu/%-3zu %5zu/%-3zu\n", sq, tr.name.c_str(),
                to_string(tr.model.type), t.found ? to_string(t.model.type) : "-", iou, axis, tok,
                views.size(), sok, views.size());
    std::fflush(stdout);
  }
  bar.update(frames_total, frames_total);
  bar.done();
  json sum;
  sum["preset"] = preset;
  sum["sequences"] = nseq;
  sum["mean_iou"] = nseq ? iou_sum / double(nseq) : 0.0;
  sum["type_right"] = type_ok;
  sum["teach_states_within_tolerance"] = th_n ? double(th_ok) / double(th_n) : 0.0;
  sum["states_within_tolerance"] = se_n ? double(se_ok) / double(se_n) : 0.0;
  sum["teach_ms_per_sequence"] = nseq ? teach_ms / double(nseq) : 0.0;
  sum["state_ms_per_frame"] = state_calls ? state_ms / double(state_calls) : 0.0;
  std::printf(
      "all: %zu sequences, mean IoU %.3f, type right %zu/%zu, taught states within 5 deg / 5 cm "
      "%.3f, DDD-SE states within 5 deg / 5 cm %.3f, teach %.0f ms/sequence, state %.1f ms/frame\n",
      nseq, sum["mean_iou"].get<double>(), type_ok, nseq,
      sum["teach_states_within_tolerance"].get<double>(),
      sum["states_within_tolerance"].get<double>(), sum["teach_ms_per_sequence"].get<double>(),
      sum["state_ms_per_frame"].get<double>());
  json doc;
  doc["schema"] = "doorgeom.eval_teach.v1";
  doc["summary"] = sum;
  doc["sequences"] = rows;
  write_json(out, doc);
  return 0;
}

const register_command reg_teach{
    {"teach",
     "SEQUENCE_DIR [--json MODEL.json] [--preset paper|improved] [--params FILE] "
     "[--dump-params]",
     "door/drawer model from a demonstration sequence (DDD-THD)", &run_teach}};
const register_command reg_state{{"state",
                                  "MODEL.json DEPTH --camera camera.json [--mask M.png] "
                                  "[--json OUT] [--preset P] [--params FILE] [--dump-params]",
                                  "state of a taught door/drawer from one depth image (DDD-SE)",
                                  &run_state}};
const register_command reg_fit{{"fit articulation", "TRACK.log [--json OUT]",
                                "rigid / prismatic / revolute joint of a tracked point", &run_fit}};
const register_command reg_eval_teach{
    {"eval teach",
     "DATASET_DIR [--preset paper|improved] [--params FILE] [--dump-params] [--json OUT] "
     "[--sequence N] [--progress]",
     "score teach and state on a doorgeom-synth demonstration dataset", &run_eval_teach}};

}  // namespace
}  // namespace doorgeom::tool
