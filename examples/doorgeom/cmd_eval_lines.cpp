// SPDX-License-Identifier: BSD-3-Clause
// `doorgeom eval lines DATASET_DIR`: runs the line-segment door detector (lsd-door-detection-
// indoor-vehicle) on every frame of a dataset written by doorgeom-synth and scores it against the
// ground truth (docs/synth.md: DIR/dataset.json lists the frames; per frame K, K_gray.png and
// K_truth.json). Scoring is synth/score_doors.hpp: in-scope doors are closed doors whose frame is
// fully in view and at least 0.05 W wide; a detection matches one at IoU >= 0.5 (one to one);
// detections on other doors are ignored; unmatched detections overlapping a distractor (fire
// cabinet, poster, painting, window, ...) are counted apart. Prints a table per image size and in
// total: precision, recall, F1, and the false positives on distractors. --json OUT writes the
// rows and a "frames" list: per frame its counts and every detection with its label ("tp", "fp",
// "distractor" plus the distractor's "kind", "ignored"), corners, scores and segments.
// --by-kind also prints the in-scope doors, true positives and recall per door kind: framed or
// frameless (the truth's has_frame), glazed or not (its glass).
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>

#include <doorgeom/detect/line_door_detector.hpp>
#include <doorgeom/synth/registry.hpp>
#include <doorgeom/synth/score_doors.hpp>

#include "cli.hpp"
#include "image_io.hpp"
#include "json.hpp"
#include "line_door_options.hpp"
#include "output_file.hpp"

namespace doorgeom::tool {
namespace {

// Every size and coordinate read from a truth file is checked before it is converted: a camera
// width of 1e300 or a non-integral width is an error naming the file and the field.
constexpr double max_coordinate_px = 1e7;
constexpr int max_image_side_px = 1 << 20;

polygon<double> read_polygon(const json& o, const char* key, const std::string& where) {
  polygon<double> p;
  const auto v = o.find(key);
  if (v == o.end() || v->is_null()) return p;
  const std::string what = where + ": " + key;
  if (!v->is_array()) throw usage_error{what + ": expected an array of [x, y] points"};
  for (const auto& q : *v) {
    if (!q.is_array() || q.size() != 2)
      throw usage_error{what + ": expected an array of [x, y] points"};
    p.push_back({to_number_in(q[0], what + " x", -max_coordinate_px, max_coordinate_px),
                 to_number_in(q[1], what + " y", -max_coordinate_px, max_coordinate_px)});
  }
  return p;
}

bool read_bool(const json& o, const char* key, bool fallback) {
  const auto v = o.find(key);
  return v != o.end() && v->is_boolean() ? v->get<bool>() : fallback;
}

std::string read_string(const json& o, const char* key, const std::string& fallback) {
  const auto v = o.find(key);
  return v != o.end() && v->is_string() ? v->get<std::string>() : fallback;
}

/// A {"x1", "y1", "x2", "y2"} segment of a truth file (missing coordinates are 0).
segment2f truth_segment(const json& g, const std::string& where) {
  if (!g.is_object()) throw usage_error{where + ": segments must be objects"};
  float c[4] = {0, 0, 0, 0};
  const char* keys[4] = {"x1", "y1", "x2", "y2"};
  for (int k = 0; k < 4; ++k)
    if (const auto v = g.find(keys[k]); v != g.end())
      c[k] = static_cast<float>(
          to_number_in(*v, where + ": segments." + keys[k], -max_coordinate_px, max_coordinate_px));
  return {{c[0], c[1]}, {c[2], c[3]}};
}

/// The parts of a doorgeom-synth-truth/1 document that door scoring needs.
synth::frame_truth parse_truth(const json& doc, const std::string& path) {
  if (!doc.is_object()) throw usage_error{path + ": expected a JSON object"};
  if (read_string(doc, "schema", "") != "doorgeom-synth-truth/1")
    throw usage_error{path + ": not a doorgeom-synth-truth/1 file"};
  synth::frame_truth t;
  if (const auto c = doc.find("camera"); c != doc.end() && c->is_object()) {
    if (const auto w = c->find("width"); w != c->end())
      t.camera.width = to_int(*w, path + ": camera.width", 0, max_image_side_px);
    if (const auto h = c->find("height"); h != c->end())
      t.camera.height = to_int(*h, path + ": camera.height", 0, max_image_side_px);
  }
  if (const auto doors = doc.find("doors"); doors != doc.end() && doors->is_array())
    for (const auto& d : *doors) {
      if (!d.is_object()) throw usage_error{path + ": doors must be objects"};
      synth::door_truth door;
      door.doorway_camera.fill(synth::vec3d::Zero());  // Eigen leaves it uninitialized
      door.open = read_bool(d, "open", false);
      door.has_leaf = read_bool(d, "has_leaf", true);
      door.has_frame = read_bool(d, "has_frame", true);
      door.glass = read_bool(d, "glass", false);
      door.frame_px = read_polygon(d, "frame_px", path);
      door.leaf_px = read_polygon(d, "leaf_px", path);
      t.doors.push_back(std::move(door));
    }
  if (const auto ds = doc.find("distractors"); ds != doc.end() && ds->is_array())
    for (const auto& d : *ds) {
      if (!d.is_object()) throw usage_error{path + ": distractors must be objects"};
      synth::distractor_truth x;
      x.outline_px = read_polygon(d, "outline_px", path);
      t.distractors.push_back(std::move(x));
    }
  return t;
}

struct row {
  std::size_t frames = 0, in_scope = 0;
  synth::door_score score;
};

/// One frame's entry of the --json "frames" list: its counts and every detection with its label
/// ("tp", "fp", "distractor": a false positive on a distractor, then "kind" names it, or
/// "ignored": on an out-of-scope door), so that the false positives can be looked at one by one.
json frame_json(const std::string& name, const synth::door_score& s,
                const line_door_result<float>& r, const synth::frame_truth& truth,
                const std::vector<std::string>& kinds, int width, int height,
                const synth::door_scoring& scoring) {
  json j;
  j["frame"] = name;
  const std::pair<const char*, double> counts[] = {{"tp", double(s.counts.true_positives)},
                                                   {"fp", double(s.counts.false_positives)},
                                                   {"fn", double(s.counts.false_negatives)},
                                                   {"distractor_fp", double(s.distractor_fp)}};
  for (const auto& c : counts) j[c.first] = out_number(c.second, 17);
  j["detections"] = json::array();
  for (std::size_t k = 0; k < r.doors.size(); ++k) {
    const auto& d = r.doors[k];
    // The label of a detection on its own (scoring is one to one; the overlap filter leaves
    // no two detections on one door, so alone and together agree).
    const auto one =
        synth::score_doors(std::vector<quad<float>>{d.corners}, truth, width, height, scoring);
    const char* label = one.counts.true_positives ? "tp"
                        : one.ignored             ? "ignored"
                        : one.distractor_fp       ? "distractor"
                                                  : "fp";
    std::string kind;
    if (one.distractor_fp) {
      polygon<double> det;
      for (const auto& c : d.corners) det.push_back(c.cast<double>());
      det = convex_hull(det);
      double best = 0;
      for (std::size_t i = 0; i < truth.distractors.size() && i < kinds.size(); ++i) {
        const double v = iou(det, convex_hull(truth.distractors[i].outline_px));
        if (v > best) best = v, kind = kinds[i];
      }
    }
    json det;
    det["label"] = label;
    if (!kind.empty()) det["kind"] = kind;
    det["polygon"] = out_points(d.corners.begin(), d.corners.end());
    const std::pair<const char*, double> fields[] = {
        {"confidence", d.confidence}, {"fill_ratio", d.fill_ratio}, {"delta", d.delta},
        {"lambda", d.lambda},         {"aspect", d.aspect},         {"casing_step", d.casing_step},
        {"glazing", d.glazing}};
    for (const auto& f : fields) det[f.first] = out_number(f.second);
    const std::pair<const char*, const segment2f*> segs[] = {
        {"left", &d.left}, {"right", &d.right}, {"head", &d.head}};
    for (const auto& g : segs) det[g.first] = out_segment(*g.second);
    det["skirting_left"] = d.skirting_left ? out_segment(*d.skirting_left) : json(nullptr);
    det["skirting_right"] = d.skirting_right ? out_segment(*d.skirting_right) : json(nullptr);
    j["detections"].push_back(std::move(det));
  }
  return j;
}

void print_row(const std::string& name, const row& r) {
  const auto prf = r.score.counts.scores();
  const double share =
      r.score.detections ? double(r.score.distractor_fp) / double(r.score.detections) : 0.0;
  std::printf("%-10s %6zu %8zu %6zu %5zu %5zu %5zu %7zu %9.3f %7.3f %7.3f %9zu (%.1f%%)\n",
              name.c_str(), r.frames, r.in_scope, r.score.detections, r.score.counts.true_positives,
              r.score.counts.false_positives, r.score.counts.false_negatives, r.score.ignored,
              prf.precision, prf.recall, prf.f1, r.score.distractor_fp, 100.0 * share);
}

json row_json(const std::string& name, const row& r) {
  const auto prf = r.score.counts.scores();
  const std::pair<const char*, double> fields[] = {
      {"frames", double(r.frames)},
      {"in_scope_doors", double(r.in_scope)},
      {"detections", double(r.score.detections)},
      {"true_positives", double(r.score.counts.true_positives)},
      {"false_positives", double(r.score.counts.false_positives)},
      {"false_negatives", double(r.score.counts.false_negatives)},
      {"ignored", double(r.score.ignored)},
      {"distractor_false_positives", double(r.score.distractor_fp)},
      {"precision", prf.precision},
      {"recall", prf.recall},
      {"f1", prf.f1}};
  json j;
  j["size"] = name;
  for (const auto& f : fields) j[f.first] = out_number(f.second, 17);
  return j;
}

int run_eval_lines(const std::vector<std::string>& args) {
  CLI::App app{
      "Score the line-segment door detector on a doorgeom-synth dataset: precision, "
      "recall, F1 and false positives on distractors, per image size and in total",
      "doorgeom eval lines"};
  init_app(app);
  std::string dir, params_path, preset = "improved", json_path, segments_from = "lsd",
                                max_pixels_text = std::to_string(default_max_pixels);
  double iou_threshold = 0.5;
  bool by_kind = false, dump_params = false, progress = false;
  app.add_option("DATASET_DIR", dir,
                 "directory written by doorgeom-synth (dataset.json; per frame K_gray.png or "
                 "K_rgb.png and K_truth.json)");
  app.add_option("--preset", preset, preset_help());
  app.add_option("--params", params_path,
                 "parameter file (JSON, schema doorgeom.line_door_params.v1; docs/cli.md)");
  app.add_flag("--dump-params", dump_params,
               "print the effective parameters as a --params file and exit (no DATASET_DIR "
               "needed)");
  app.add_option("--iou", iou_threshold,
                 "a detection matches a door at polygon IoU >= this, in (0, 1]");
  app.add_option("--segments", segments_from,
                 "lsd: the detector's own segments; truth: the frame's ground-truth segments "
                 "(scores the door search alone)");
  app.add_option("--json", json_path,
                 "write the rows and, per frame, every detection with its label (tp, fp, "
                 "distractor, ignored) here");
  app.add_flag("--by-kind", by_kind,
               "also print in-scope doors, true positives and recall per door kind (framed or "
               "frameless, glazed or not)");
  app.add_flag("--progress", progress,
               "a progress line on stderr (default: only when stderr is a terminal)");
  add_max_pixels(app, max_pixels_text);
  if (!parse_args(app, args)) return 0;
  const line_door_options opt =
      line_door_options_from(preset, app.count("--preset") > 0, params_path);
  if (dump_params) {
    write_stdout(dump_json(line_door_options_json(opt), 2));
    return 0;
  }
  if (dir.empty()) throw usage_error{"DATASET_DIR is required (see doorgeom eval lines --help)"};
  if (segments_from != "lsd" && segments_from != "truth")
    throw usage_error{"--segments must be lsd or truth"};
  if (!(iou_threshold > 0 && iou_threshold <= 1))
    throw usage_error{"--iou must be a number in (0, 1]"};
  const std::size_t max_pixels = parse_max_pixels(max_pixels_text);
  progress_line bar("eval lines", progress);

  const std::string index_path = dir + "/dataset.json";
  struct stat st {};
  if (::stat(index_path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
    throw usage_error{dir + ": not a doorgeom-synth dataset (cannot read dataset.json)"};
  const json index = read_json_file(index_path);
  if (!index.is_object() || read_string(index, "schema", "") != "doorgeom-synth-dataset/1" ||
      !index.contains("frames") || !index["frames"].is_array())
    throw usage_error{index_path + ": not a doorgeom-synth-dataset/1 file"};
  const json& frames = index["frames"];
  const std::string dataset_preset = read_string(index, "preset", "?");
  // A set of a generator preset without closed doors in view (rgbd, 3-D, hallway, ...) would
  // score 0 / 0: refuse it. Hand-made sets (a preset name the generator does not know) are read.
  for (const auto& e : synth::presets::registry())
    if (dataset_preset == e.name && dataset_preset != "corridor_lines" &&
        (e.variant_of == nullptr || std::string(e.variant_of) != "corridor_lines"))
      throw usage_error{dir + ": a doorgeom-synth set of preset '" + dataset_preset +
                        "'; eval lines scores corridor_lines sets and their variants"};
  if (const auto c = index.find("count");
      c != index.end() && c->is_number_unsigned() && c->get<std::uint64_t>() != frames.size())
    throw usage_error{index_path + ": count " + c->dump() + " but " +
                      std::to_string(frames.size()) + " frames listed"};

  // Every frame's files first: a missing one stops the run before any work, naming the file.
  auto is_file = [](const std::string& path) {
    struct stat fs {};
    return ::stat(path.c_str(), &fs) == 0 && S_ISREG(fs.st_mode);
  };
  for (const auto& f : frames) {
    if (!f.is_string()) throw usage_error{index_path + ": frames must be strings"};
    const std::string base = dir + "/" + f.get<std::string>();
    if (!is_file(base + "_gray.png") && !is_file(base + "_rgb.png"))
      throw usage_error{base + "_rgb.png: no such file (and no _gray.png; listed in " + index_path +
                        ")"};
    if (!is_file(base + "_truth.json"))
      throw usage_error{base + "_truth.json: no such file (listed in " + index_path + ")"};
  }

  synth::door_scoring scoring;
  scoring.iou_threshold = iou_threshold;
  std::map<std::string, row> by_size;
  row total;
  line_door_detector_workspace ws;
  line_door_result<float> result;
  std::vector<quad<float>> quads;
  json frames_json = json::array();  // the --json "frames" list
  // --by-kind: in-scope doors and true positives per door kind (framed or not x glazed or not)
  std::size_t kind_in_scope[4] = {0, 0, 0, 0}, kind_tp[4] = {0, 0, 0, 0};
  std::vector<std::size_t> matched_doors;  // per frame: the truth doors a detection matched
  auto kind_of = [](const synth::door_truth& d) {
    return (d.has_frame ? 0 : 2) + (d.glass ? 1 : 0);
  };
  std::size_t frames_done = 0;
  for (const auto& f : frames) {
    bar.update(frames_done++, frames.size());
    if (!f.is_string()) throw usage_error{index_path + ": frames must be strings"};
    const std::string frame_name = f.get<std::string>();
    const std::string base = dir + "/" + frame_name;
    loaded_image img;
    std::string error;
    if (!read_image(base + "_gray.png", img, error, max_pixels) &&
        !read_image(base + "_rgb.png", img, error, max_pixels))
      throw usage_error{error};
    const auto gray = to_gray8(img);
    const json truth_doc = read_json_file(base + "_truth.json");
    const auto truth = parse_truth(truth_doc, base + "_truth.json");
    if (segments_from == "truth") {
      // The door search alone: the frame's ground-truth segments instead of the detector's (the
      // edge image for the fill ratio still comes from the front end). Separates what the
      // segment detector loses from what the door search loses.
      line_door_frontend_params edges_only = opt.frontend;
      edges_only.edge_quant = 0;  // no second LSD pass: the truth gives every door edge
      line_door_frontend(image_view<const std::uint8_t>(gray.view()), edges_only, ws);
      ws.segments.clear();
      if (const auto segs = truth_doc.find("segments"); segs != truth_doc.end() && segs->is_array())
        for (const auto& g : *segs) ws.segments.push_back(truth_segment(g, base + "_truth.json"));
      detect_line_doors(ws.segments, image_view<const std::uint8_t>(ws.edges.view()), gray.width(),
                        gray.height(), opt.doors, ws.doors, result,
                        image_view<const std::uint8_t>(ws.smoothed.view()));
    } else {
      detect_line_doors(image_view<const std::uint8_t>(gray.view()), opt.doors, opt.frontend, ws,
                        result);
    }
    quads.clear();
    for (const auto& d : result.doors) quads.push_back(d.corners);
    const auto s =
        synth::score_doors(quads, truth, gray.width(), gray.height(), scoring, &matched_doors);
    std::size_t in_scope = 0;
    for (const auto& d : truth.doors)
      if (synth::in_scope(d, gray.width(), gray.height(), scoring)) {
        ++in_scope;
        ++kind_in_scope[kind_of(d)];
      }
    for (std::size_t k : matched_doors) ++kind_tp[kind_of(truth.doors[k])];
    if (!json_path.empty()) {
      std::vector<std::string> kinds;
      if (const auto ds = truth_doc.find("distractors"); ds != truth_doc.end() && ds->is_array())
        for (const auto& d : *ds)
          kinds.push_back(d.is_object() ? read_string(d, "kind", "?") : "?");
      frames_json.push_back(
          frame_json(frame_name, s, result, truth, kinds, gray.width(), gray.height(), scoring));
    }
    row& r = by_size[std::to_string(gray.width()) + "x" + std::to_string(gray.height())];
    for (row* x : {&r, &total}) {
      ++x->frames;
      x->in_scope += in_scope;
      x->score += s;
    }
  }

  bar.update(frames.size(), frames.size());
  bar.done();
  std::printf(
      "doorgeom eval lines: %s (%s, %zu frames), preset %s, IoU >= %.2f, segments from %s\n",
      dir.c_str(), dataset_preset.c_str(), total.frames,
      opt.preset == "paper" ? "paper" : "improved", iou_threshold,
      segments_from == "truth" ? "the ground truth" : "doorgeom's LSD");
  std::printf("%-10s %6s %8s %6s %5s %5s %5s %7s %9s %7s %7s %s\n", "size", "frames", "in-scope",
              "detect", "TP", "FP", "FN", "ignored", "precision", "recall", "F1", "distractor FP");
  for (const auto& [name, r] : by_size) print_row(name, r);
  print_row("all", total);
  if (by_kind) {
    std::printf("%-18s %8s %5s %7s\n", "door kind", "in-scope", "TP", "recall");
    const char* names[4] = {"framed", "framed, glazed", "frameless", "frameless, glazed"};
    for (int k = 0; k < 4; ++k)
      std::printf("%-18s %8zu %5zu %7.3f\n", names[k], kind_in_scope[k], kind_tp[k],
                  kind_in_scope[k] ? double(kind_tp[k]) / double(kind_in_scope[k]) : 0.0);
  }

  if (!json_path.empty()) {
    json j;
    j["schema"] = "doorgeom.eval_lines.v1";
    j["dataset"] = dir;
    j["dataset_preset"] = dataset_preset;
    j["preset"] = opt.preset == "paper" ? "paper" : "improved";
    j["iou"] = out_number(iou_threshold);
    j["rows"] = json::array();
    for (const auto& [name, r] : by_size) j["rows"].push_back(row_json(name, r));
    j["rows"].push_back(row_json("all", total));
    j["frames"] = std::move(frames_json);
    write_file_atomically(json_path, dump_json(j, 1));  // temporary + rename; io_error: exit 2
  }
  return 0;
}

const register_command reg_eval_lines{
    {"eval lines",
     "DATASET_DIR [--preset improved|paper] [--params FILE] [--dump-params] [--iou T] "
     "[--segments lsd|truth] [--json OUT] [--by-kind] [--progress] [--max-pixels N]",
     "score the line-segment door detector on a doorgeom-synth dataset (precision, recall, F1, "
     "false positives on distractors)",
     run_eval_lines}};

}  // namespace
}  // namespace doorgeom::tool
