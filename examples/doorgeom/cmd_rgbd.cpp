// SPDX-License-Identifier: BSD-3-Clause
// `doorgeom detect rgbd RGB.png DEPTH.(pfm|png) [--json OUT] [--overlay OUT.png]`: open doors and
// empty doorways in one colour image and one depth image of the same size
// (monocular-depth-door-detection-thesis, include/doorgeom/detect/rgbd_door_detector.hpp). Depth:
// PFM float (any unit, as doorgeom-synth writes metres; NaN missing) or 16-bit PNG millimetres
// (0 missing). JSON: {"width", "height", "preset", "doors": [{"polygon": [[x, y] x 4], "doorway":
// [[x, y] x 4] or null, "kind": "open_door" | "doorway", "config", "score"}]}, corners top-left,
// top-right, bottom-right, bottom-left.
//
// `doorgeom eval rgbd DATASET_DIR [--preset paper|improved] [--depth file|exact] [--json OUT]`:
// the thesis' §5.2 area metrics and detection precision / recall on a doorgeom-synth
// open_doors_rgbd dataset (docs/rgbd.md, "Evaluation" says what is scored and how).
//
// Both take `--params FILE` and `--dump-params` (rgbd_options.hpp, docs/cli.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <doorgeom/detect/rgbd_door_detector.hpp>
#include <doorgeom/eval/detection_metrics.hpp>
#include <doorgeom/synth.hpp>

#include "cli.hpp"
#include "depth_io.hpp"
#include "draw.hpp"
#include "image_io.hpp"
#include "json.hpp"
#include "output_file.hpp"
#include "rgbd_options.hpp"
#include "synth_dataset.hpp"

namespace doorgeom::tool {
namespace {

/// The options both rgbd commands share: --preset, --params, --dump-params.
struct rgbd_cli {
  std::string preset = "improved", params_path;
  bool dump_params = false;

  void add(CLI::App& app) {
    app.add_option("--preset", preset, preset_help());
    app.add_option("--params", params_path,
                   "parameter file (JSON, schema doorgeom.rgbd_params.v1; docs/cli.md): its "
                   "preset, then each key overrides one field");
    app.add_flag("--dump-params", dump_params,
                 "print the effective parameters as a --params file and exit (no input needed)");
  }

  /// The effective options; prints them and returns false for --dump-params.
  bool options(const CLI::App& app, rgbd_options& o) const {
    o = rgbd_options_from(preset, app.count("--preset") > 0, params_path);
    if (!dump_params) return true;
    write_stdout(dump_json(rgbd_options_json(o), 2));
    return false;
  }
};

/// The colour file as interleaved 8-bit RGB; exit 2 unless it has 3 or 4 channels.
std::vector<std::uint8_t> read_colour(const std::string& path, int& w, int& h) {
  loaded_image img;
  std::string error;
  if (!read_image(path, img, error)) throw usage_error{error};
  if (img.channels != 3 && img.channels != 4)
    throw usage_error{path + ": a colour image needs 3 or 4 channels, this one has " +
                      std::to_string(img.channels)};
  w = img.width;
  h = img.height;
  return to_rgb8(img);
}

image<float> read_depth_file(const std::string& path) {
  image<float> d;
  std::string error;
  if (!read_depth(path, d, error)) throw usage_error{error};
  return d;
}

json corners(const quad<float>& q) {
  json a = json::array();
  for (const auto& c : q) a.push_back({double(c.x()), double(c.y())});
  return a;
}

json door_json(const rgbd_door& d) {
  json o;
  o["polygon"] = corners(d.polygon);
  o["doorway"] = d.has_doorway ? corners(d.doorway) : json(nullptr);
  o["kind"] = d.kind();
  o["config"] = to_string(d.config);
  o["score"] = d.score;
  return o;
}

/// The overlay: the dimmed image, the depth lines (cyan), each open door (pink) and its doorway
/// (violet) with its score, and a legend; written into `out` (committed by the caller).
void draw_overlay(output_file& out, const std::vector<std::uint8_t>& colour, int w, int h,
                  const rgbd_door_result& r) {
  canvas c(w, h);
  for (std::size_t i = 0; i < c.pixels.size(); ++i)
    c.pixels[i] = static_cast<std::uint8_t>(colour[i] / 2 + 40);
  const int scale = text_scale(h);
  auto quad_lines = [&](const quad<float>& q, rgb col) {
    for (std::size_t k = 0; k < 4; ++k)
      c.line(q[k].x(), q[k].y(), q[(k + 1) % 4].x(), q[(k + 1) % 4].y(), col, 1 + 2 * scale);
  };
  for (const auto& l : r.depth_lines.vertical)
    c.line(l.a.x(), l.a.y(), l.b.x(), l.b.y(), {0, 200, 255});
  for (const auto& l : r.depth_lines.horizontal)
    c.line(l.a.x(), l.a.y(), l.b.x(), l.b.y(), {0, 200, 255});
  for (const auto& d : r.doors) {
    if (d.has_doorway) quad_lines(d.doorway, {150, 80, 230});
    quad_lines(d.polygon, {255, 80, 200});
    char label[32];
    std::snprintf(label, sizeof label, "%.2f", d.score);
    c.label(static_cast<int>(d.polygon[0].x()) + 3 * scale,
            static_cast<int>(d.polygon[0].y()) + 3 * scale, label, {255, 80, 200}, scale);
  }
  c.legend({{{255, 80, 200}, "open doors (score)"},
            {{150, 80, 230}, "doorways"},
            {{0, 200, 255}, "depth lines"}},
           scale);
  if (!write_png_rgb8(out.temp_path(), c.width, c.height, c.pixels.data()))
    throw io_error{"cannot write " + out.path()};
}

int run_detect(const std::vector<std::string>& args) {
  CLI::App app{"Open doors and doorways in a colour and a depth image (monocular-depth thesis)",
               "doorgeom detect rgbd"};
  init_app(app);
  std::string rgb_path, depth_path, json_path, overlay_path;
  rgbd_cli common;
  app.add_option("RGB", rgb_path, "colour image (PNG, JPEG, ...)");
  app.add_option("DEPTH", depth_path, "depth: PFM float or 16-bit PNG millimetres");
  app.add_option("--json", json_path, "write the detections here (default: stdout)");
  app.add_option("--overlay", overlay_path, "draw the detections on the image (PNG)");
  common.add(app);
  if (!parse_args(app, args)) return 0;
  rgbd_options opt;
  if (!common.options(app, opt)) return 0;
  if (rgb_path.empty() || depth_path.empty())
    throw usage_error{"RGB and DEPTH are required (see doorgeom detect rgbd --help)"};
  const rgbd_door_params& p = opt.params;
  int w = 0, h = 0;
  const std::vector<std::uint8_t> rgb = read_colour(rgb_path, w, h);
  const image<float> depth = read_depth_file(depth_path);
  if (depth.width() != w || depth.height() != h)
    throw usage_error{"colour " + std::to_string(w) + "x" + std::to_string(h) + " and depth " +
                      std::to_string(depth.width()) + "x" + std::to_string(depth.height()) +
                      " differ in size"};
  const rgbd_door_result r = detect_rgbd_doors<float>(
      interleaved_view<const std::uint8_t>(rgb.data(), w, h, 3), depth.view(), p);
  json doc;
  doc["schema"] = "doorgeom.rgbd_doors.v1";
  doc["width"] = w;
  doc["height"] = h;
  doc["preset"] = opt.preset;
  doc["doors"] = json::array();
  for (const auto& d : r.doors) doc["doors"].push_back(door_json(d));
  const std::string text = dump_json(doc, 2);
  // Every output goes to a temporary file first; all are renamed only when all are written.
  std::vector<output_file> outputs;
  if (!overlay_path.empty()) {
    outputs.emplace_back(overlay_path);
    draw_overlay(outputs.back(), rgb, w, h, r);
  }
  if (json_path.empty()) {
    write_stdout(text);
  } else {
    outputs.emplace_back(json_path);
    outputs.back().write(text);
  }
  for (auto& o : outputs) o.commit();
  return 0;
}

// ---------------------------------------------------------------- eval rgbd

polygon<double> read_poly(const json& v) {
  polygon<double> p;
  if (!v.is_array()) return p;
  for (const auto& c : v)
    if (c.is_array() && c.size() == 2 && c[0].is_number() && c[1].is_number())
      p.push_back({c[0].get<double>(), c[1].get<double>()});
  return p;
}

polygon<double> clip_to_image(const polygon<double>& p, int w, int h) {
  if (p.size() < 3) return {};
  const polygon<double> r{{-0.5, -0.5}, {w - 0.5, -0.5}, {w - 0.5, h - 0.5}, {-0.5, h - 0.5}};
  return intersect_convex(convex_hull(p), r);
}

polygon<double> to_poly(const quad<float>& q) {
  polygon<double> p;
  for (const auto& c : q) p.push_back(c.cast<double>());
  return convex_hull(p);
}

/// Ground truth of one frame as scored (docs/rgbd.md): targets, ignored doors, negatives.
struct frame_truth {
  std::vector<polygon<double>> targets, ignored, windows, closed;
};

frame_truth parse_truth_entries(const json& doc, int w, int h) {
  frame_truth t;
  for (const auto& d : doc.value("doors", json::array())) {
    const polygon<double> dw = read_poly(d.value("doorway_px", json()));
    const polygon<double> clipped = clip_to_image(dw, w, h);
    if (area(clipped) <= 0) continue;
    const bool target = d.value("open", false) || !d.value("has_leaf", true);
    if (!target) {
      t.closed.push_back(clipped);
      continue;
    }
    // in scope: the doorway's sides and top in view (the thesis' assumptions 1-2, §4.1)
    bool scope = dw.size() >= 3;
    for (const auto& c : dw)
      if (!(c.x() >= 0 && c.x() <= w - 1 && c.y() >= 0 - 1e9)) scope = false;
    double top = 1e300;
    for (const auto& c : dw) top = std::min(top, c.y());
    if (!(top >= 0)) scope = false;
    (scope ? t.targets : t.ignored).push_back(clipped);
  }
  for (const auto& x : doc.value("distractors", json::array()))
    if (x.value("kind", "") == "window") {
      const polygon<double> o = clip_to_image(read_poly(x.value("outline_px", json())), w, h);
      if (area(o) > 0) t.windows.push_back(o);
    }
  return t;
}

frame_truth parse_frame_truth(const json& doc, const std::string& path, int w, int h) {
  if (!doc.is_object() || doc.value("schema", "") != "doorgeom-synth-truth/1")
    throw usage_error{path + ": not a doorgeom-synth-truth/1 file"};
  try {
    return parse_truth_entries(doc, w, h);
  } catch (const json::exception& e) {  // a door or distractor of another shape
    throw usage_error{path + ": malformed doorgeom-synth-truth/1 file (" + e.what() + ")"};
  }
}

bool mostly_on(const polygon<double>& det, const std::vector<polygon<double>>& regions) {
  const double a = area(det);
  for (const auto& g : regions)
    if (a > 0 && intersection_area(det, g) > 0.5 * a) return true;
  return false;
}

struct tally {
  std::size_t frames = 0, scored = 0, targets = 0, empty_fp = 0, window_fp = 0, closed_fp = 0;
  double precision = 0, recall = 0, f1 = 0, accuracy = 0;
  detection_counts counts;
  void add(const area_scores& s) {
    precision += s.precision, recall += s.recall, f1 += s.f1, accuracy += s.accuracy;
    ++scored;
  }
  json as_json() const {
    const double n = scored ? double(scored) : 1.0;
    const prf d = counts.scores();
    return {{"frames", frames},
            {"frames_with_doors", scored},
            {"doors", targets},
            {"area_precision", precision / n},
            {"area_recall", recall / n},
            {"area_f1", f1 / n},
            {"area_accuracy", accuracy / n},
            {"tp", counts.true_positives},
            {"fp", counts.false_positives},
            {"fn", counts.false_negatives},
            {"precision", d.precision},
            {"recall", d.recall},
            {"window_fp", window_fp},
            {"closed_door_fp", closed_fp},
            {"empty_frame_fp", empty_fp}};
  }
};

void print_row(const std::string& name, const tally& t) {
  const json j = t.as_json();
  std::printf(
      "%-9s %6zu %6zu %5zu  %6.3f %6.3f %6.3f %6.3f  %4zu %4zu %4zu %6.3f %6.3f  %6zu %6zu %6zu\n",
      name.c_str(), t.frames, t.scored, t.targets, j["area_precision"].get<double>(),
      j["area_recall"].get<double>(), j["area_f1"].get<double>(), j["area_accuracy"].get<double>(),
      t.counts.true_positives, t.counts.false_positives, t.counts.false_negatives,
      j["precision"].get<double>(), j["recall"].get<double>(), t.window_fp, t.closed_fp,
      t.empty_fp);
}

int run_eval(const std::vector<std::string>& args) {
  CLI::App app{"Score the RGB + depth door detector on a doorgeom-synth open_doors_rgbd dataset",
               "doorgeom eval rgbd"};
  init_app(app);
  std::string dir, json_path, depth_mode = "file";
  double iou_threshold = 0.5;
  bool progress = false;
  rgbd_cli common;
  app.add_option("DATASET_DIR", dir,
                 "directory written by doorgeom-synth --preset open_doors_rgbd");
  common.add(app);
  app.add_option("--depth", depth_mode,
                 "file: the dataset's K_depth.pfm (else K_depth.png; the preset's sensor); "
                 "exact: the renderer's exact depth, re-rendered from dataset.json");
  app.add_option("--iou", iou_threshold, "polygon IoU of a detection match");
  app.add_option("--json", json_path, "write per-frame scores and totals here");
  app.add_flag("--progress", progress,
               "a progress line on stderr (default: only when stderr is a terminal)");
  if (!parse_args(app, args)) return 0;
  rgbd_options opt;
  if (!common.options(app, opt)) return 0;
  if (dir.empty()) throw usage_error{"DATASET_DIR is required (see doorgeom eval rgbd --help)"};
  const rgbd_door_params& p = opt.params;
  const std::string& preset = opt.preset;
  if (depth_mode != "file" && depth_mode != "exact")
    throw usage_error{"--depth must be file or exact, not '" + depth_mode + "'"};
  if (!(iou_threshold > 0 && iou_threshold <= 1)) throw usage_error{"--iou must be in (0, 1]"};
  const synth_dataset set = read_synth_dataset(dir, "eval rgbd", {"open_doors_rgbd"});
  const std::string& preset_name = set.preset;
  const auto number_of = [&](const char* key) -> std::uint64_t {
    const auto v = set.index.find(key);
    if (v == set.index.end()) return 0;
    if (!v->is_number_unsigned())
      throw usage_error{set.index_path + ": " + key + " must be a non-negative integer"};
    return v->get<std::uint64_t>();
  };
  const std::uint64_t seed = number_of("seed");
  const std::size_t start = static_cast<std::size_t>(number_of("start"));
  // Every frame's files first: a missing one stops the run before any work, naming the file.
  struct frame_files {
    std::string name, rgb, depth, truth;
  };
  std::vector<frame_files> files;
  for (const std::string& name : set.frames)
    files.push_back({name, frame_file(set, name, {"_rgb.png"}),
                     depth_mode == "exact" ? std::string()
                                           : frame_file(set, name, {"_depth.pfm", "_depth.png"}),
                     frame_file(set, name, {"_truth.json"})});

  std::map<std::string, tally> by_size;
  tally total;
  json frames = json::array();
  rgbd_door_workspace ws;
  rgbd_door_result r;
  double ms = 0;
  std::size_t k = 0;
  progress_line bar("eval rgbd", progress);
  for (const frame_files& f : files) {
    bar.update(k, files.size());
    const std::string& name = f.name;
    int w = 0, h = 0;
    const std::vector<std::uint8_t> rgb = read_colour(f.rgb, w, h);
    image<float> depth;
    if (depth_mode == "exact") {
      const synth::frame fr = synth::render(synth::presets::open_doors_rgbd(seed, start + k));
      depth = fr.exact_depth;
    } else {
      depth = read_depth_file(f.depth);
    }
    ++k;
    if (depth.width() != w || depth.height() != h)
      throw usage_error{name + ": colour and depth differ in size"};
    const frame_truth t = parse_frame_truth(read_json_file(f.truth), f.truth, w, h);
    const auto t0 = std::chrono::steady_clock::now();
    detect_rgbd_doors<float>(interleaved_view<const std::uint8_t>(rgb.data(), w, h, 3),
                             depth.view(), p, ws, r);
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    // Detections on out-of-scope doors are neither right nor wrong: left out.
    std::vector<polygon<double>> regions, outer;
    std::size_t windows = 0, closed = 0;
    for (const auto& d : r.doors) {
      const polygon<double> o = clip_to_image(to_poly(d.has_doorway ? d.doorway : d.polygon), w, h);
      if (mostly_on(o, t.ignored)) continue;
      outer.push_back(o);
      regions.push_back(o);
      if (d.has_doorway) regions.push_back(clip_to_image(to_poly(d.polygon), w, h));
    }
    const detection_result m = match_detections(outer, t.targets, iou_threshold);
    for (const std::size_t i : m.unmatched_detections) {
      windows += mostly_on(outer[i], t.windows);
      closed += mostly_on(outer[i], t.closed);
    }
    const area_scores s = area_metrics(regions, t.targets);
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    for (tally* a : {&by_size[size], &total}) {
      ++a->frames;
      a->targets += t.targets.size();
      a->counts += m.counts;
      a->window_fp += windows;
      a->closed_fp += closed;
      if (!t.targets.empty())
        a->add(s);
      else if (!outer.empty())
        ++a->empty_fp;
    }
    json fj = {{"frame", name},
               {"doors", t.targets.size()},
               {"detections", outer.size()},
               {"tp", m.counts.true_positives},
               {"fp", m.counts.false_positives},
               {"fn", m.counts.false_negatives},
               {"window_fp", windows},
               {"closed_door_fp", closed}};
    if (!t.targets.empty())
      fj["area"] = {
          {"precision", s.precision}, {"recall", s.recall}, {"f1", s.f1}, {"accuracy", s.accuracy}};
    frames.push_back(fj);
  }
  bar.update(k, files.size());
  bar.done();
  std::printf("doorgeom eval rgbd: %s (%s, seed %llu, %zu frames), preset %s, depth %s\n",
              dir.c_str(), preset_name.c_str(), static_cast<unsigned long long>(seed), k,
              preset.c_str(), depth_mode == "exact" ? "exact (re-rendered)" : "from the files");
  std::printf(
      "area metrics (thesis §5.2) averaged over the frames with an in-scope door; "
      "detections matched at IoU %.2f\n",
      iou_threshold);
  std::printf("%-9s %6s %6s %5s  %6s %6s %6s %6s  %4s %4s %4s %6s %6s  %6s %6s %6s\n", "size",
              "frames", "scored", "doors", "P", "R", "F1", "acc", "TP", "FP", "FN", "det_P",
              "det_R", "window", "closed", "empty");
  for (const auto& [name, t] : by_size) print_row(name, t);
  print_row("all", total);
  std::printf("detector time %.1f ms per frame\n", k ? ms / double(k) : 0.0);
  if (!json_path.empty()) {
    json doc = {{"schema", "doorgeom.eval_rgbd.v1"},
                {"dataset", dir},
                {"preset", preset},
                {"depth", depth_mode},
                {"iou", iou_threshold},
                {"total", total.as_json()},
                {"frames", frames}};
    for (const auto& [name, t] : by_size) doc["by_size"][name] = t.as_json();
    write_file_atomically(json_path, dump_json(doc, 2));
  }
  return 0;
}

const register_command reg_detect{
    {"detect rgbd",
     "RGB.png DEPTH.(pfm|png) [--json OUT] [--overlay OUT.png] [--preset P] [--params FILE] "
     "[--dump-params]",
     "open doors and doorways from colour + depth (monocular-depth thesis)", &run_detect}};
const register_command reg_eval{
    {"eval rgbd",
     "DATASET_DIR [--preset P] [--params FILE] [--dump-params] [--depth file|exact] [--iou T] "
     "[--json OUT] [--progress]",
     "area metrics (thesis §5.2) of detect rgbd on an open_doors_rgbd dataset", &run_eval}};

}  // namespace
}  // namespace doorgeom::tool
