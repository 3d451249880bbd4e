// SPDX-License-Identifier: BSD-3-Clause
// `doorgeom detect hallway FRAMES_DIR` and `doorgeom eval hallway DATASET_DIR`: the hallway
// doorway detector (hallway-doorway-depth-colour, detect/hallway_doorway_detector.hpp) on a sweep
// of colour + depth frames.
//
// detect: FRAMES_DIR holds NNNNNN_rgb.png and NNNNNN_depth.(pfm|png) pairs, taken in name order
// (doorgeom-synth writes them; a .pfm is preferred to a .png of the same frame). The depth may be
// smaller than the colour images; it is scaled to them (§4.2.1.1) or, with --calibration FILE (a
// JSON object with "camera", "depth_camera" and "T_camera_depth" as in a doorgeom-synth truth
// file), reprojected. --json OUT writes {"offsets_px", "offsets_y_px", "scores", "direction",
// "panorama": {"width", "height"}, "wall_depth_m", "doorways": [{"x0_px", "x1_px", "x0_m",
// "x1_m", "depth_offset_m", "delta_e"}], "rejected": [...]}; --panorama OUT.png the colour
// panorama with the doorways (green) and rejected recesses (orange) drawn.
//
// eval: on a doorgeom-synth hallway_sweep or hallway_cases set, sweep by sweep (12 frames each,
// the truth's "sequence"), the registration error against the truth offsets (the x shift of the
// same ground-truth outline between consecutive frames) and the doorways at interval IoU >= 0.5,
// by case (synth/presets.hpp hallway_cases_options).
//
// Both take `--params FILE` and `--dump-params` (hallway_options.hpp, docs/cli.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <dirent.h>

#include <doorgeom/detect/hallway_doorway_detector.hpp>
#include <doorgeom/synth/presets.hpp>

#include "cli.hpp"
#include "depth_io.hpp"
#include "draw.hpp"
#include "hallway_options.hpp"
#include "image_io.hpp"
#include "json.hpp"
#include "output_file.hpp"
#include "synth_dataset.hpp"

namespace doorgeom::tool {
namespace {

struct loaded_frame {
  std::string name;
  std::vector<std::uint8_t> rgb;
  int width = 0, height = 0;
  image<float> depth;
};

std::vector<std::string> list_dir(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = opendir(dir.c_str());
  if (!d) throw usage_error{dir + ": cannot open the directory"};
  while (dirent* e = readdir(d)) names.emplace_back(e->d_name);
  closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

bool ends_with(const std::string& s, const std::string& t) {
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

/// The frame prefixes of FRAMES_DIR with their depth files (file comment).
std::vector<std::pair<std::string, std::string>> frame_files(const std::string& dir) {
  const std::vector<std::string> names = list_dir(dir);
  std::map<std::string, int> rgb;
  std::map<std::string, std::string> depth;
  for (const std::string& n : names) {
    if (ends_with(n, "_rgb.png")) rgb[n.substr(0, n.size() - 8)] = 1;
    if (ends_with(n, "_depth.pfm")) depth[n.substr(0, n.size() - 10)] = n;
    if (ends_with(n, "_depth.png") && !depth.count(n.substr(0, n.size() - 10)))
      depth[n.substr(0, n.size() - 10)] = n;
  }
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [p, one] : rgb) {
    (void)one;
    if (!depth.count(p))
      throw usage_error{dir + ": unpaired frames: " + p + "_rgb.png has no depth"};
    out.emplace_back(p, dir + "/" + depth[p]);
  }
  for (const auto& [p, f] : depth)
    if (!rgb.count(p)) throw usage_error{dir + ": unpaired frames: " + f + " has no colour image"};
  if (out.empty()) throw usage_error{dir + ": no frames (NNNNNN_rgb.png + NNNNNN_depth.pfm|png)"};
  return out;
}

loaded_frame load_frame(const std::string& dir, const std::string& prefix,
                        const std::string& depth_path) {
  loaded_frame f;
  f.name = prefix;
  loaded_image im;
  std::string err;
  if (!read_image(dir + "/" + prefix + "_rgb.png", im, err)) throw usage_error{err};
  f.rgb = to_rgb8(im);
  f.width = im.width;
  f.height = im.height;
  if (!read_depth(depth_path, f.depth, err)) throw usage_error{err};
  return f;
}

std::optional<depth_calibration> read_calibration(const json& j, pinhole_camerad& colour,
                                                  const std::string& where) {
  auto cam = [](const json& c) {
    pinhole_camerad k;
    k.width = c.at("width").get<int>();
    k.height = c.at("height").get<int>();
    k.fx = c.at("fx").get<double>();
    k.fy = c.at("fy").get<double>();
    k.cx = c.at("cx").get<double>();
    k.cy = c.at("cy").get<double>();
    return k;
  };
  try {
    colour = cam(j.at("camera"));
    depth_calibration c;
    c.depth_camera = cam(j.at("depth_camera"));
    const json& T = j.at("T_camera_depth");
    if (!T.is_array() || T.size() != 16)
      throw usage_error{where + ": T_camera_depth must be 16 numbers"};
    Eigen::Matrix4d m;
    for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = T[static_cast<std::size_t>(i)].get<double>();
    c.T_camera_depth.matrix() = m;
    return c;
  } catch (const json::exception& e) {
    throw usage_error{where +
                      ": not a calibration (camera, depth_camera, T_camera_depth): " + e.what()};
  }
}

/// The options both hallway commands share: --preset, --params, --dump-params.
struct hallway_cli {
  std::string preset = "improved", params_path;
  bool dump_params = false;

  void add(CLI::App& app) {
    app.add_option("--preset", preset, preset_help());
    app.add_option("--params", params_path,
                   "parameter file (JSON, schema doorgeom.hallway_params.v1; docs/cli.md): its "
                   "preset, then each key overrides one field");
    app.add_flag("--dump-params", dump_params,
                 "print the effective parameters as a --params file and exit (no input needed)");
  }

  /// The options from --preset and --params (a command's own overrides come after).
  hallway_options options(const CLI::App& app) const {
    return hallway_options_from(preset, app.count("--preset") > 0, params_path);
  }

  /// Prints `o` and returns false for --dump-params.
  bool proceed(const hallway_options& o) const {
    if (!dump_params) return true;
    write_stdout(dump_json(hallway_options_json(o), 2));
    return false;
  }
};

hallway_sweep make_sweep(const std::vector<loaded_frame>& frames) {
  hallway_sweep s;
  for (const loaded_frame& f : frames) {
    hallway_frame h;
    h.colour = rgb8_view(f.rgb.data(), f.width, f.height, 3);
    h.depth = f.depth.view();
    s.frames.push_back(h);
  }
  // without a calibration: a 60-degree colour camera (metres along the wall only)
  if (!frames.empty())
    s.colour_camera =
        pinhole_camerad::from_hfov(frames[0].width, frames[0].height, 1.0471975511965976);
  return s;
}

json result_json(const hallway_doorway_result& r) {
  json j;
  j["schema"] = "doorgeom.hallway_doorways.v1";
  j["offsets_px"] = r.offsets_px;
  j["offsets_y_px"] = r.offsets_y_px;
  json scores = json::array();
  for (double s : r.scores) scores.push_back(std::isfinite(s) ? json(s) : json(nullptr));
  j["scores"] = scores;
  j["peak_widths_px"] = r.peak_widths_px;
  j["ambiguous"] = r.ambiguous;
  j["direction"] =
      r.direction == 0 ? "none" : (r.direction > 0 ? "left_to_right" : "right_to_left");
  j["panorama"] = {{"width", r.width}, {"height", r.height}};
  j["wall_depth_m"] = r.wall_depth_m;
  j["doorways"] = json::array();
  for (const hallway_doorway& d : r.doorways)
    j["doorways"].push_back({{"x0_px", d.x0_px},
                             {"x1_px", d.x1_px},
                             {"x0_m", d.x0_m},
                             {"x1_m", d.x1_m},
                             {"depth_offset_m", d.depth_offset_m},
                             {"delta_e", d.delta_e}});
  j["rejected"] = json::array();
  for (const hallway_rejection& d : r.rejected)
    j["rejected"].push_back({{"x0_px", d.x0_px},
                             {"x1_px", d.x1_px},
                             {"depth_offset_m", d.depth_offset_m},
                             {"delta_e", d.delta_e},
                             {"reason", d.reason}});
  return j;
}

/// The colour panorama with each doorway's columns outlined (green) and labelled with its depth
/// offset and colour difference, the rejected recesses (orange) thin, and a legend.
canvas panorama_picture(const hallway_doorway_result& r) {
  canvas c(r.width, r.height);
  c.pixels.assign(r.panorama_rgb.begin(), r.panorama_rgb.end());
  const int scale = text_scale(c.height);
  auto columns = [&](int x0, int x1, rgb col, int thickness) {
    const double y1 = c.height - 1 - thickness / 2, y0 = thickness / 2;
    const std::vector<Eigen::Vector2d> box = {{x0, y0}, {x1 - 1, y0}, {x1 - 1, y1}, {x0, y1}};
    c.polygon(box, col, thickness);
  };
  for (const auto& x : r.rejected) columns(x.x0_px, x.x1_px, {255, 170, 0}, 1);
  for (const auto& d : r.doorways) {
    columns(d.x0_px, d.x1_px, {0, 255, 90}, 1 + 2 * scale);
    char label[64];
    std::snprintf(label, sizeof label, "%.2f m, dE %.0f", d.depth_offset_m, d.delta_e);
    c.label(d.x0_px + 3 * scale, c.height / 2, label, {0, 255, 90}, scale);
  }
  c.legend({{{0, 255, 90}, "doorways (depth offset, colour difference)"},
            {{255, 170, 0}, "rejected recesses"}},
           scale);
  return c;
}

int run_detect(const std::vector<std::string>& args) {
  CLI::App app{
      "Doorways in a hallway sweep of colour + depth frames (hallway-doorway-depth-colour)",
      "doorgeom detect hallway"};
  init_app(app);
  std::string dir, json_path, panorama_path, calibration_path;
  hallway_cli common;
  app.add_option("FRAMES_DIR", dir, "directory of NNNNNN_rgb.png + NNNNNN_depth.(pfm|png)");
  app.add_option("--json", json_path, "write the result as JSON here");
  app.add_option("--panorama", panorama_path,
                 "write the colour panorama with the doorways drawn and a legend (PNG) here");
  app.add_option(
      "--calibration", calibration_path,
      "JSON with camera, depth_camera, T_camera_depth (e.g. a doorgeom-synth truth file)");
  common.add(app);
  if (!parse_args(app, args)) return 0;
  const hallway_options opt = common.options(app);
  if (!common.proceed(opt)) return 0;
  if (dir.empty()) throw usage_error{"FRAMES_DIR is required (see doorgeom detect hallway --help)"};
  const hallway_doorway_params& p = opt.params;
  std::vector<loaded_frame> frames;
  for (const auto& [prefix, depth] : frame_files(dir))
    frames.push_back(load_frame(dir, prefix, depth));
  hallway_sweep sweep = make_sweep(frames);
  if (!calibration_path.empty())
    sweep.calibration =
        read_calibration(read_json_file(calibration_path), sweep.colour_camera, calibration_path);
  const hallway_doorway_result r = detect_hallway_doorways(sweep, p);
  std::optional<output_file> json_out, png_out;
  if (!json_path.empty()) {
    json_out.emplace(json_path);
    json_out->write(dump_json(result_json(r), 2));
  }
  if (!panorama_path.empty()) {
    png_out.emplace(panorama_path);
    if (r.width == 0) throw usage_error{"cannot write " + panorama_path + ": empty panorama"};
    const canvas c = panorama_picture(r);
    if (!write_png_rgb8(png_out->temp_path(), c.width, c.height, c.pixels.data()))
      throw usage_error{"cannot write " + panorama_path};
  }
  if (json_out) json_out->commit();
  if (png_out) png_out->commit();
  std::printf("%zu frames, %s, panorama %dx%d, %zu doorway(s)\n", frames.size(),
              r.direction > 0 ? "left to right" : (r.direction < 0 ? "right to left" : "one frame"),
              r.width, r.height, r.doorways.size());
  for (const hallway_doorway& d : r.doorways)
    std::printf("  doorway columns [%d, %d) = [%.3f, %.3f] m, %.3f m deep, delta-E %.1f\n", d.x0_px,
                d.x1_px, d.x0_m, d.x1_m, d.depth_offset_m, d.delta_e);
  return 0;
}

// ---------------------------------------------------------------------------------------------
// eval

struct case_tally {
  int sweeps = 0, truth = 0, tp = 0, fp = 0, sweeps_with_detection = 0;
};

double interval_iou(double a0, double a1, double b0, double b1) {
  const double inter = std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
  const double uni = std::max(a1, b1) - std::min(a0, b0);
  return uni > 0 ? inter / uni : 0.0;
}

/// x extent of a polygon [[x, y], ...] of a truth file.
bool x_extent(const json& poly, double& x0, double& x1) {
  if (!poly.is_array() || poly.empty()) return false;
  x0 = 1e300;
  x1 = -1e300;
  for (const json& q : poly) {
    x0 = std::min(x0, q.at(0).get<double>());
    x1 = std::max(x1, q.at(0).get<double>());
  }
  return true;
}

/// The outline (door: doorway_px; else a distractor) of `instance` in a truth file.
bool outline_of(const json& truth, int instance, double& x0, double& x1) {
  for (const json& d : truth.at("doors"))
    if (d.at("instance").get<int>() == instance) return x_extent(d.at("doorway_px"), x0, x1);
  for (const json& d : truth.at("distractors"))
    if (d.at("instance").get<int>() == instance) return x_extent(d.at("outline_px"), x0, x1);
  return false;
}

int run_eval_checked(const std::vector<std::string>& args) {
  CLI::App app{"Score the hallway doorway detector on a doorgeom-synth hallway set",
               "doorgeom eval hallway"};
  init_app(app);
  std::string dir, json_path;
  int max_peak_width = -1, strip_width = -1;
  double ambiguity_drop = -1;
  bool progress = false;
  hallway_cli common;
  app.add_option("DATASET_DIR", dir, "a doorgeom-synth hallway_sweep or hallway_cases dataset");
  common.add(app);
  app.add_option("--max-peak-width", max_peak_width,
                 "override registration.max_peak_width_px (-1: the preset's or the file's; "
                 "applied after --params)");
  app.add_option("--strip-width", strip_width,
                 "override registration.strip_width_px (-1: the preset's or the file's)");
  app.add_option("--ambiguity-drop", ambiguity_drop,
                 "override registration.ambiguity_drop (-1: the preset's or the file's)");
  app.add_option("--json", json_path, "write per-sweep figures as JSON here");
  app.add_flag("--progress", progress,
               "a progress line on stderr (default: only when stderr is a terminal)");
  if (!parse_args(app, args)) return 0;
  hallway_options opt = common.options(app);
  hallway_doorway_params& p = opt.params;
  if (max_peak_width >= 0) p.registration.max_peak_width_px = max_peak_width;
  if (strip_width >= 0) p.registration.strip_width_px = strip_width;
  if (ambiguity_drop >= 0) p.registration.ambiguity_drop = ambiguity_drop;
  p.validate();  // the overrides too: doorgeom::invalid_argument naming the field, exit 2
  if (!common.proceed(opt)) return 0;
  if (dir.empty()) throw usage_error{"DATASET_DIR is required (see doorgeom eval hallway --help)"};
  const std::string& preset = opt.preset;
  const synth_dataset ds =
      read_synth_dataset(dir, "eval hallway", {"hallway_sweep", "hallway_cases"});
  const std::string& set = ds.preset;
  // Every frame's files first (a missing one stops before any work), then the sweeps from the
  // truths' "sequence".
  struct frame_paths {
    std::string depth, truth;
  };
  std::map<std::string, frame_paths> paths;
  for (const std::string& name : ds.frames) {
    frame_file(ds, name, {"_rgb.png"});
    paths[name] = {frame_file(ds, name, {"_depth.pfm", "_depth.png"}),
                   frame_file(ds, name, {"_truth.json"})};
  }
  std::map<int, std::vector<std::string>> sweeps;
  for (const std::string& name : ds.frames) {
    const std::string& tp = paths[name].truth;
    const json t = read_json_file(tp);
    const auto seq = t.is_object() ? t.find("sequence") : t.end();
    if (seq == t.end() || !seq->is_number_integer())
      throw usage_error{tp + ": not a hallway truth file (no integer \"sequence\")"};
    sweeps[seq->get<int>()].push_back(name);
  }
  const char* case_names[3] = {"recessed, coloured", "recessed, same colour", "flush poster"};
  case_tally cases[3];
  std::vector<double> errors;
  int within2_markers[2] = {0, 0}, pairs_markers[2] = {0, 0}, within2_exposure[2] = {0, 0},
      pairs_exposure[2] = {0, 0};
  json per_sweep = json::array();
  double total_ms = 0;
  progress_line bar("eval hallway", progress);
  std::size_t frames_done = 0;
  for (const auto& [seq, names] : sweeps) {
    bar.update(frames_done, ds.frames.size());
    frames_done += names.size();
    const synth::presets::hallway_sweep_options o =
        set == "hallway_cases"
            ? synth::presets::hallway_cases_options(static_cast<std::size_t>(seq))
            : synth::presets::hallway_sweep_options{};
    std::vector<loaded_frame> frames;
    std::vector<json> truth;
    for (const std::string& n : names) {
      frames.push_back(load_frame(dir, n, paths[n].depth));
      truth.push_back(read_json_file(paths[n].truth));
    }
    hallway_sweep sweep = make_sweep(frames);
    sweep.calibration = read_calibration(truth[0], sweep.colour_camera, paths[names[0]].truth);
    const auto t0 = std::chrono::steady_clock::now();
    const hallway_doorway_result r = detect_hallway_doorways(sweep, p);
    total_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    // truth offsets: the x shift of the same outline between consecutive frames
    std::vector<double> true_dx;
    int target = -1;  // the door (or, without one, the widest poster)
    {
      const json& doors = truth[0].at("doors");
      if (!doors.empty()) target = doors[0].at("instance").get<int>();
      double widest = 0;
      if (target < 0)
        for (const json& d : truth[0].at("distractors")) {
          double a, b;
          if (x_extent(d.at("outline_px"), a, b) && b - a > widest) {
            widest = b - a;
            target = d.at("instance").get<int>();
          }
        }
    }
    for (std::size_t k = 0; k + 1 < truth.size(); ++k) {
      double a0, a1, b0, b1;
      if (!outline_of(truth[k], target, a0, a1) || !outline_of(truth[k + 1], target, b0, b1))
        throw usage_error{"truth of sweep " + std::to_string(seq) + ": no common outline"};
      true_dx.push_back(a0 - b0);
    }
    // truth placement and the target's interval in panorama columns
    std::vector<double> X(truth.size(), 0.0);
    for (std::size_t k = 1; k < truth.size(); ++k) X[k] = X[k - 1] + true_dx[k - 1];
    const double xmin = *std::min_element(X.begin(), X.end());
    double best_c = 1e300, t0x = 0, t1x = 0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      double a, b;
      if (!outline_of(truth[k], target, a, b)) continue;
      const double c = std::fabs(0.5 * (a + b) - 0.5 * frames[k].width);
      if (c < best_c) {
        best_c = c;
        t0x = a + std::round(X[k] - xmin);
        t1x = b + std::round(X[k] - xmin);
      }
    }
    json errs = json::array();
    for (std::size_t k = 0; k < true_dx.size(); ++k) {
      const double e = k < r.offsets_px.size() ? std::fabs(r.offsets_px[k] - true_dx[k]) : 1e9;
      errors.push_back(e);
      errs.push_back(e);
      const bool ok = e <= 2.0;
      within2_markers[o.markers ? 0 : 1] += ok;
      ++pairs_markers[o.markers ? 0 : 1];
      within2_exposure[o.exposure_per_frame ? 1 : 0] += ok;
      ++pairs_exposure[o.exposure_per_frame ? 1 : 0];
    }
    const int c = static_cast<int>(o.wall_case);
    case_tally& ct = cases[c];
    ++ct.sweeps;
    const bool has_door = o.wall_case != synth::presets::hallway_case::flush_poster;
    ct.truth += has_door;
    int matched = 0;
    for (const hallway_doorway& d : r.doorways) {
      const bool m = matched == 0 && interval_iou(d.x0_px, d.x1_px, t0x, t1x) >= 0.5;
      if (m)
        ++matched;
      else
        ++ct.fp;
    }
    ct.tp += has_door ? matched : 0;
    if (!has_door) ct.fp += matched;
    ct.sweeps_with_detection += !r.doorways.empty();
    per_sweep.push_back({{"sequence", seq},
                         {"case", case_names[c]},
                         {"markers", o.markers},
                         {"exposure_per_frame", o.exposure_per_frame},
                         {"reverse", o.reverse},
                         {"offset_errors_px", errs},
                         {"truth_interval_px", {t0x, t1x}},
                         {"result", result_json(r)}});
  }
  bar.update(ds.frames.size(), ds.frames.size());
  bar.done();
  double mean = 0;
  int within = 0;
  for (double e : errors) {
    mean += e;
    within += e <= 2.0;
  }
  const double n = std::max<double>(1, errors.size());
  std::printf("%s, %zu sweeps, preset %s, %.1f ms per sweep\n", set.c_str(), sweeps.size(),
              preset.c_str(), total_ms / std::max<std::size_t>(1, sweeps.size()));
  std::printf("registration: %zu pairs, mean error %.2f px, within 2 px %.1f %%\n", errors.size(),
              mean / n, 100.0 * within / n);
  auto share = [](int a, int b) { return b > 0 ? 100.0 * a / b : 0.0; };
  std::printf("  markers: %.1f %% of %d pairs; no markers: %.1f %% of %d\n",
              share(within2_markers[0], pairs_markers[0]), pairs_markers[0],
              share(within2_markers[1], pairs_markers[1]), pairs_markers[1]);
  std::printf("  one exposure per sweep: %.1f %% of %d pairs; exposure per frame: %.1f %% of %d\n",
              share(within2_exposure[0], pairs_exposure[0]), pairs_exposure[0],
              share(within2_exposure[1], pairs_exposure[1]), pairs_exposure[1]);
  std::printf("%-24s %6s %6s %4s %4s %9s %7s %s\n", "case", "sweeps", "doors", "tp", "fp",
              "precision", "recall", "sweeps with a detection");
  for (int c = 0; c < 3; ++c) {
    const case_tally& t = cases[c];
    if (t.sweeps == 0) continue;
    const double prec = t.tp + t.fp > 0 ? static_cast<double>(t.tp) / (t.tp + t.fp) : 1.0;
    const double rec = t.truth > 0 ? static_cast<double>(t.tp) / t.truth : 0.0;
    std::printf("%-24s %6d %6d %4d %4d %9.3f %7.3f %d\n", case_names[c], t.sweeps, t.truth, t.tp,
                t.fp, prec, rec, t.sweeps_with_detection);
  }
  if (!json_path.empty()) {
    json j{{"schema", "doorgeom.eval_hallway.v1"},
           {"preset", preset},
           {"dataset", set},
           {"mean_offset_error_px", mean / n},
           {"share_within_2px", within / n},
           {"sweeps", per_sweep}};
    write_file_atomically(json_path, dump_json(j, 1));
  }
  return 0;
}

int run_eval(const std::vector<std::string>& args) {
  try {
    return run_eval_checked(args);
  } catch (const json::exception& e) {  // a truth file of another shape (a key, a type)
    throw usage_error{std::string("eval hallway: a doorgeom-synth truth file of another shape (") +
                      e.what() + ")"};
  }
}

const register_command reg_detect{
    {"detect hallway",
     "FRAMES_DIR [--json OUT] [--panorama OUT.png] [--calibration FILE] "
     "[--preset paper|improved] [--params FILE] [--dump-params]",
     "doorways in a colour + depth hallway sweep (hallway paper)", run_detect}};
const register_command reg_eval{
    {"eval hallway",
     "DATASET_DIR [--preset paper|improved] [--params FILE] [--dump-params] [--json OUT] "
     "[--progress]",
     "score the hallway doorway detector on a doorgeom-synth set", run_eval}};

}  // namespace
}  // namespace doorgeom::tool
