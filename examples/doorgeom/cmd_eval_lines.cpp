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
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <doorgeom/detect/line_door_detector.hpp>
#include <doorgeom/synth/score_doors.hpp>

#include "cli.hpp"
#include "image_io.hpp"
#include "json.hpp"
#include "line_door_options.hpp"

namespace doorgeom::tool {
namespace {

bool read_text(const std::string& path, std::string& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::stringstream ss;
  ss << f.rdbuf();
  out = ss.str();
  return true;
}

json read_json(const std::string& path) {
  std::string text;
  if (!read_text(path, text)) throw usage_error{path + ": cannot read"};
  try {
    return json::parse(text);
  } catch (const std::exception& e) {
    throw usage_error{path + ": " + e.what()};
  }
}

polygon<double> read_polygon(const json* v, const std::string& where) {
  polygon<double> p;
  if (!v || v->type == json::kind::null) return p;
  if (!v->is_array()) throw usage_error{where + ": expected an array of [x, y] points"};
  for (const auto& q : v->a) {
    if (!q.is_array() || q.a.size() != 2 || !q.a[0].is_number() || !q.a[1].is_number())
      throw usage_error{where + ": expected an array of [x, y] points"};
    p.push_back({q.a[0].n, q.a[1].n});
  }
  return p;
}

bool read_bool(const json& o, const char* key, bool fallback) {
  const json* v = o.find(key);
  return v && v->type == json::kind::boolean ? v->b : fallback;
}

/// The parts of a doorgeom-synth-truth/1 document that door scoring needs.
synth::frame_truth parse_truth(const json& doc, const std::string& path) {
  if (!doc.is_object()) throw usage_error{path + ": expected a JSON object"};
  const json* schema = doc.find("schema");
  if (!schema || schema->s != "doorgeom-synth-truth/1")
    throw usage_error{path + ": not a doorgeom-synth-truth/1 file"};
  synth::frame_truth t;
  if (const json* c = doc.find("camera")) {
    t.camera.width = static_cast<int>(c->number_or("width", 0));
    t.camera.height = static_cast<int>(c->number_or("height", 0));
  }
  if (const json* doors = doc.find("doors"); doors && doors->is_array())
    for (const auto& d : doors->a) {
      synth::door_truth door;
      door.doorway_camera.fill(synth::vec3d::Zero());  // Eigen leaves it uninitialized
      door.open = read_bool(d, "open", false);
      door.has_leaf = read_bool(d, "has_leaf", true);
      door.has_frame = read_bool(d, "has_frame", true);
      door.glass = read_bool(d, "glass", false);
      door.frame_px = read_polygon(d.find("frame_px"), path + ": frame_px");
      door.leaf_px = read_polygon(d.find("leaf_px"), path + ": leaf_px");
      t.doors.push_back(std::move(door));
    }
  if (const json* ds = doc.find("distractors"); ds && ds->is_array())
    for (const auto& d : ds->a) {
      synth::distractor_truth x;
      x.outline_px = read_polygon(d.find("outline_px"), path + ": outline_px");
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
void write_frame(json_writer& j, const std::string& name, const synth::door_score& s,
                 const line_door_result<float>& r, const synth::frame_truth& truth,
                 const std::vector<std::string>& kinds, int width, int height,
                 const synth::door_scoring& scoring) {
  j.raw("{");
  j.key("frame");
  j.string(name);
  const std::pair<const char*, double> counts[] = {{"tp", double(s.counts.true_positives)},
                                                   {"fp", double(s.counts.false_positives)},
                                                   {"fn", double(s.counts.false_negatives)},
                                                   {"distractor_fp", double(s.distractor_fp)}};
  for (const auto& c : counts) {
    j.raw(", ");
    j.key(c.first);
    j.number(c.second);
  }
  j.raw(", ");
  j.key("detections");
  j.raw("[");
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
    j.raw(k ? ",\n   {" : "\n   {");
    j.key("label");
    j.string(label);
    if (!kind.empty()) {
      j.raw(", ");
      j.key("kind");
      j.string(kind);
    }
    j.raw(", ");
    j.key("polygon");
    j.points(d.corners.begin(), d.corners.end());
    const std::pair<const char*, double> fields[] = {
        {"confidence", d.confidence}, {"fill_ratio", d.fill_ratio}, {"delta", d.delta},
        {"lambda", d.lambda},         {"aspect", d.aspect},         {"casing_step", d.casing_step},
        {"glazing", d.glazing}};
    for (const auto& f : fields) {
      j.raw(", ");
      j.key(f.first);
      j.number(f.second);
    }
    const std::pair<const char*, const segment2f*> segs[] = {
        {"left", &d.left}, {"right", &d.right}, {"head", &d.head}};
    for (const auto& g : segs) {
      j.raw(", ");
      j.key(g.first);
      j.segment(*g.second);
    }
    for (const auto& [key, sk] : {std::make_pair("skirting_left", &d.skirting_left),
                                  std::make_pair("skirting_right", &d.skirting_right)}) {
      j.raw(", ");
      j.key(key);
      if (*sk)
        j.segment(**sk);
      else
        j.raw("null");
    }
    j.raw("}");
  }
  j.raw("]}");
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

void write_row(json_writer& j, const std::string& name, const row& r) {
  const auto prf = r.score.counts.scores();
  j.raw("{");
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
  j.key("size");
  j.string(name);
  for (const auto& f : fields) {
    j.raw(", ");
    j.key(f.first);
    j.number(f.second);
  }
  j.raw("}");
}

int run_eval_lines(const std::vector<std::string>& args) {
  static const char* usage =
      "usage: doorgeom eval lines DATASET_DIR [--preset paper|improved] [--params FILE.json] "
      "[--iou T] [--segments lsd|truth] [--json OUT] [--by-kind]";
  std::string dir, params_path, preset, json_path, segments_from = "lsd";
  double iou_threshold = 0.5;
  bool by_kind = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag) -> std::string {
      if (i + 1 >= args.size()) throw usage_error{std::string(flag) + " needs a value"};
      return args[++i];
    };
    if (a == "--params")
      params_path = value("--params");
    else if (a == "--preset")
      preset = value("--preset");
    else if (a == "--json")
      json_path = value("--json");
    else if (a == "--by-kind")
      by_kind = true;
    else if (a == "--segments") {
      segments_from = value("--segments");
      if (segments_from != "lsd" && segments_from != "truth")
        throw usage_error{"--segments must be lsd or truth"};
    } else if (a == "--iou") {
      const std::string v = value("--iou");
      char* end = nullptr;
      iou_threshold = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(iou_threshold > 0 && iou_threshold <= 1))
        throw usage_error{"--iou must be a number in (0, 1]"};
    } else if (!a.empty() && a[0] == '-')
      throw usage_error{"unknown option " + a};
    else if (dir.empty())
      dir = a;
    else
      throw usage_error{"more than one dataset directory given"};
  }
  if (dir.empty()) throw usage_error{usage};
  line_door_options opt;
  if (!params_path.empty()) opt = load_line_door_options(params_path);
  if (!preset.empty()) {
    if (!params_path.empty())
      throw usage_error{"give either --preset or --params (its \"preset\" key)"};
    if (preset == "paper") {
      opt.doors = line_door_params::paper();
      opt.frontend = line_door_frontend_params::paper();
    } else if (preset == "improved") {
      opt.doors = line_door_params{};
    } else
      throw usage_error{"--preset must be paper or improved"};
    opt.preset = preset == "paper" ? "paper" : "improved";
  }

  const std::string index_path = dir + "/dataset.json";
  std::string text;
  if (!read_text(index_path, text))
    throw usage_error{dir + ": not a doorgeom-synth dataset (cannot read dataset.json)"};
  const json index = read_json(index_path);
  const json* schema = index.find("schema");
  const json* frames = index.find("frames");
  if (!index.is_object() || !schema || schema->s != "doorgeom-synth-dataset/1" || !frames ||
      !frames->is_array())
    throw usage_error{index_path + ": not a doorgeom-synth-dataset/1 file"};
  const json* ds_preset = index.find("preset");
  const std::string dataset_preset =
      ds_preset && ds_preset->type == json::kind::string ? ds_preset->s : "?";

  synth::door_scoring scoring;
  scoring.iou_threshold = iou_threshold;
  std::map<std::string, row> by_size;
  row total;
  line_door_detector_workspace ws;
  line_door_result<float> result;
  std::vector<quad<float>> quads;
  json_writer frames_json;  // the --json "frames" list
  // --by-kind: in-scope doors and true positives per door kind (framed or not x glazed or not)
  std::size_t kind_in_scope[4] = {0, 0, 0, 0}, kind_tp[4] = {0, 0, 0, 0};
  std::vector<std::size_t> matched_doors;  // per frame: the truth doors a detection matched
  auto kind_of = [](const synth::door_truth& d) {
    return (d.has_frame ? 0 : 2) + (d.glass ? 1 : 0);
  };
  for (const auto& f : frames->a) {
    if (f.type != json::kind::string) throw usage_error{index_path + ": frames must be strings"};
    const std::string base = dir + "/" + f.s;
    loaded_image img;
    std::string error;
    if (!read_image(base + "_gray.png", img, error) && !read_image(base + "_rgb.png", img, error))
      throw usage_error{error};
    const auto gray = to_gray8(img);
    const json truth_doc = read_json(base + "_truth.json");
    const auto truth = parse_truth(truth_doc, base + "_truth.json");
    if (segments_from == "truth") {
      // The door search alone: the frame's ground-truth segments instead of the detector's (the
      // edge image for the fill ratio still comes from the front end). Separates what the
      // segment detector loses from what the door search loses.
      line_door_frontend_params edges_only = opt.frontend;
      edges_only.edge_quant = 0;  // no second LSD pass: the truth gives every door edge
      line_door_frontend(image_view<const std::uint8_t>(gray.view()), edges_only, ws);
      ws.segments.clear();
      if (const json* segs = truth_doc.find("segments"); segs && segs->is_array())
        for (const auto& g : segs->a)
          ws.segments.push_back({{float(g.number_or("x1", 0)), float(g.number_or("y1", 0))},
                                 {float(g.number_or("x2", 0)), float(g.number_or("y2", 0))}});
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
      if (const json* ds = truth_doc.find("distractors"); ds && ds->is_array())
        for (const auto& d : ds->a) {
          const json* k = d.find("kind");
          kinds.push_back(k && k->type == json::kind::string ? k->s : "?");
        }
      frames_json.raw(frames_json.out.empty() ? "\n  " : ",\n  ");
      write_frame(frames_json, f.s, s, result, truth, kinds, gray.width(), gray.height(), scoring);
    }
    row& r = by_size[std::to_string(gray.width()) + "x" + std::to_string(gray.height())];
    for (row* x : {&r, &total}) {
      ++x->frames;
      x->in_scope += in_scope;
      x->score += s;
    }
  }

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
    json_writer j;
    j.raw("{");
    j.key("dataset");
    j.string(dir);
    j.raw(", ");
    j.key("dataset_preset");
    j.string(dataset_preset);
    j.raw(", ");
    j.key("preset");
    j.string(opt.preset == "paper" ? "paper" : "improved");
    j.raw(", ");
    j.key("iou");
    j.number(iou_threshold);
    j.raw(",\n ");
    j.key("rows");
    j.raw("[");
    bool first = true;
    for (const auto& [name, r] : by_size) {
      j.raw(first ? "\n  " : ",\n  ");
      first = false;
      write_row(j, name, r);
    }
    j.raw(first ? "\n  " : ",\n  ");
    write_row(j, "all", total);
    j.raw("],\n ");
    j.key("frames");
    j.raw("[");
    j.raw(frames_json.out);
    j.raw("]}\n");
    std::ofstream out(json_path);
    if (!out || !(out << j.out)) throw usage_error{"cannot write " + json_path};
  }
  return 0;
}

const register_command reg_eval_lines{
    {"eval lines",
     "DATASET_DIR [--preset paper|improved] [--params FILE.json] [--iou T] [--segments lsd|truth] "
     "[--json OUT] [--by-kind]",
     "score the line-segment door detector on a doorgeom-synth dataset (precision, recall, F1, "
     "false positives on distractors)",
     run_eval_lines}};

}  // namespace
}  // namespace doorgeom::tool
