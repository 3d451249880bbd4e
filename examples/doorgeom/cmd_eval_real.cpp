// SPDX-License-Identifier: BSD-3-Clause
// Scoring on real, hand-labelled data (docs/cli.md):
//
// `doorgeom eval segments DIR [--preset P] [--smooth] [--distance PX] [--angle DEG] [--json OUT]`:
// the LSD line segments of every image NAME.(jpg|png|...) in DIR against NAME_lines.csv (the York
// Urban line-segment database's format: an optional header line, then `x1,y1,x2,y2` per segment,
// pixels; further columns ignored). Length-weighted recall and precision
// (include/doorgeom/eval/segment_metrics.hpp, segment_coverage: 2 px, 3 degrees by default), pooled
// over the images.
//
// `doorgeom eval boxes DIR [--preset P] [--params FILE] [--iou T] [--subset all|even|odd]
// [--json OUT]`: the line-segment door detector on every image NAME.(jpg|png|...) in DIR against
// NAME.json (`{"width", "height", "door": [{"box": [x0, y0, x1, y1]}, ...]}`, the DoorDetect /
// MCIndoor labels): each detected door's bounding box matched one to one at box IoU >= T (0.5);
// precision, recall and F1 over the images; per missed door, the best box IoU of a rejected
// candidate and why it was rejected (--json).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <doorgeom/detect/line_door_detector.hpp>
#include <doorgeom/eval/detection_metrics.hpp>
#include <doorgeom/eval/segment_metrics.hpp>
#include <doorgeom/image/gaussian.hpp>
#include <doorgeom/image/lsd.hpp>

#include "cli.hpp"
#include "image_io.hpp"
#include "json.hpp"
#include "line_door_options.hpp"
#include "output_file.hpp"

namespace doorgeom::tool {
namespace {

namespace fs = std::filesystem;

bool is_image_name(const fs::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return e == ".jpg" || e == ".jpeg" || e == ".png" || e == ".pgm" || e == ".ppm" || e == ".bmp" ||
         e == ".tga";
}

/// The images of `dir` in name order; usage_error when `dir` is no directory or has none.
std::vector<fs::path> list_images(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw usage_error{dir + ": not a directory"};
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file(ec) && is_image_name(e.path())) out.push_back(e.path());
  if (ec) throw usage_error{dir + ": cannot list (" + ec.message() + ")"};
  std::sort(out.begin(), out.end());
  if (out.empty()) throw usage_error{dir + ": no images (.jpg, .png, .pgm, .ppm, .bmp, .tga)"};
  return out;
}

/// `path` without its extension, plus `suffix` (NAME.jpg -> NAME_lines.csv).
std::string sibling(const fs::path& image, const std::string& suffix) {
  fs::path p = image;
  p.replace_extension();
  return p.string() + suffix;
}

image<std::uint8_t> read_gray(const fs::path& path, std::size_t max_pixels) {
  loaded_image img;
  std::string error;
  if (!read_image(path.string(), img, error, max_pixels)) throw usage_error{error};
  return to_gray8(img);
}

// ---------------------------------------------------------------- eval segments

/// Segments of a York Urban CSV file (`x1,y1,x2,y2`; further columns, as in the output of
/// `doorgeom segments`, are ignored). A first line that does not start with four numbers is a
/// header; any later such line, or a non-finite coordinate, is a usage error naming the line.
std::vector<segment2f> read_segments_csv(const std::string& path) {
  const std::string text = read_text_file(path);
  std::vector<segment2f> out;
  std::size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    double v[4];
    char tail = 0;
    const int n =
        std::sscanf(line.c_str(), "%lf , %lf , %lf , %lf %c", &v[0], &v[1], &v[2], &v[3], &tail);
    bool ok = n == 4 || (n == 5 && tail == ',');  // further columns are ignored
    for (double x : v) ok = ok && std::isfinite(x) && std::abs(x) < 1e7;
    if (!ok) {
      if (line_no == 1 && out.empty()) continue;  // header
      throw usage_error{path + ":" + std::to_string(line_no) +
                        ": expected x1,y1,x2,y2 (four finite numbers)"};
    }
    out.emplace_back(float(v[0]), float(v[1]), float(v[2]), float(v[3]));
  }
  return out;
}

int run_eval_segments(const std::vector<std::string>& args) {
  CLI::App app{
      "Score LSD line segments against hand-labelled ones (York Urban format): length-weighted "
      "recall and precision pooled over the images",
      "doorgeom eval segments"};
  init_app(app);
  std::string dir, json_path, preset = "improved",
                              max_pixels_text = std::to_string(default_max_pixels);
  bool smooth = false, progress = false;
  segment_coverage_params cov;
  app.add_option("DIR", dir, "directory of NAME.jpg|png images with NAME_lines.csv")->required();
  app.add_option("--preset", preset, "LSD parameters: " + std::string(preset_help()));
  app.add_flag("--smooth", smooth, "apply the 5x5 Gaussian of lsd-door-detection §3.2 first");
  app.add_option("--distance", cov.max_distance, "pixels from a segment that count as on it");
  app.add_option("--angle", cov.max_angle_deg, "orientation tolerance, degrees");
  app.add_option("--json", json_path, "write per-image figures and the totals here");
  app.add_flag("--progress", progress, "a progress line on stderr also when not a terminal");
  add_max_pixels(app, max_pixels_text);
  if (!parse_args(app, args)) return 0;
  check_preset(preset);
  if (!(cov.max_distance >= 0 && cov.max_distance <= 100))
    throw usage_error{"--distance must be in [0, 100] pixels"};
  if (!(cov.max_angle_deg >= 0 && cov.max_angle_deg <= 90))
    throw usage_error{"--angle must be in [0, 90] degrees"};
  const std::size_t max_pixels = parse_max_pixels(max_pixels_text);
  const std::vector<fs::path> images = list_images(dir);
  for (const auto& im : images)  // every truth file is there before any work
    if (!fs::exists(sibling(im, "_lines.csv")))
      throw usage_error{sibling(im, "_lines.csv") + ": missing (the segments of " +
                        im.filename().string() + ")"};

  const lsd_params lp = preset == "paper" ? lsd_params::paper() : lsd_params{};
  lsd_workspace ws;
  std::vector<lsd_segment> found;
  std::vector<segment2f> detected;
  segment_coverage_result recall_all, precision_all;
  std::size_t n_truth = 0, n_detected = 0;
  json per_image = json::array();
  progress_line bar("eval segments", progress);
  for (std::size_t k = 0; k < images.size(); ++k) {
    bar.update(k, images.size());
    const std::vector<segment2f> truth = read_segments_csv(sibling(images[k], "_lines.csv"));
    image<std::uint8_t> gray = read_gray(images[k], max_pixels);
    if (smooth) gray = gaussian_blur<std::uint8_t>(gray.view(), gaussian_params{});
    detect_line_segments<std::uint8_t>(gray.view(), lp, ws, found);
    detected.clear();
    for (const auto& s : found) detected.push_back(s.segment);
    const segment_coverage_result r = segment_coverage(truth, detected, cov);
    const segment_coverage_result p = segment_coverage(detected, truth, cov);
    recall_all.covered_length += r.covered_length;
    recall_all.total_length += r.total_length;
    precision_all.covered_length += p.covered_length;
    precision_all.total_length += p.total_length;
    n_truth += truth.size();
    n_detected += detected.size();
    per_image.push_back({{"image", images[k].filename().string()},
                         {"truth_segments", truth.size()},
                         {"detected_segments", detected.size()},
                         {"recall", out_number(r.ratio())},
                         {"precision", out_number(p.ratio())}});
  }
  bar.done();
  std::printf("doorgeom eval segments: %s, %zu images, LSD preset %s%s, within %g px and %g deg\n",
              dir.c_str(), images.size(), preset.c_str(), smooth ? " after the 5x5 Gaussian" : "",
              cov.max_distance, cov.max_angle_deg);
  std::printf("truth segments %zu, detected %zu\n", n_truth, n_detected);
  std::printf("length-weighted recall %.4f, precision %.4f\n", recall_all.ratio(),
              precision_all.ratio());
  if (!json_path.empty()) {
    const json doc = {{"schema", "doorgeom.eval_segments.v1"},
                      {"dataset", dir},
                      {"preset", preset},
                      {"smooth", smooth},
                      {"max_distance_px", cov.max_distance},
                      {"max_angle_deg", cov.max_angle_deg},
                      {"images", images.size()},
                      {"truth_segments", n_truth},
                      {"detected_segments", n_detected},
                      {"recall", out_number(recall_all.ratio())},
                      {"precision", out_number(precision_all.ratio())},
                      {"per_image", per_image}};
    write_file_atomically(json_path, dump_json(doc, 1));
  }
  return 0;
}

// ---------------------------------------------------------------- eval boxes

using box = polygon<double>;  // an axis-aligned rectangle, corners clockwise on screen

box make_box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// The bounding box of a detected door.
box bounding_box(const quad<float>& q) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& c : q) {
    x0 = std::min(x0, double(c.x())), y0 = std::min(y0, double(c.y()));
    x1 = std::max(x1, double(c.x())), y1 = std::max(y1, double(c.y()));
  }
  return make_box(x0, y0, x1, y1);
}

/// The "door" boxes of one label file; the image's size is checked against its "width" and
/// "height" when the file has them (labels of another scale would score nonsense).
std::vector<box> read_door_boxes(const std::string& path, int width, int height) {
  const json doc = read_json_file(path);
  if (!doc.is_object()) throw usage_error{path + ": expected a JSON object"};
  const int size[2] = {width, height};
  const char* keys[2] = {"width", "height"};
  for (int i = 0; i < 2; ++i)
    if (doc.contains(keys[i]) && to_int(doc[keys[i]], path + ": " + keys[i], 1) != size[i])
      throw usage_error{path + ": labels for an image of " + keys[i] + " " + doc[keys[i]].dump() +
                        ", the image has " + std::to_string(size[i])};
  std::vector<box> out;
  const auto doors = doc.find("door");
  if (doors == doc.end()) return out;  // an image without doors
  if (!doors->is_array()) throw usage_error{path + ": \"door\" must be an array"};
  for (std::size_t k = 0; k < doors->size(); ++k) {
    const std::string where = path + ": door[" + std::to_string(k) + "].box";
    const json& d = (*doors)[k];
    if (!d.is_object() || !d.contains("box") || !d["box"].is_array() || d["box"].size() != 4)
      throw usage_error{where + " must be [x0, y0, x1, y1]"};
    double v[4];
    for (std::size_t i = 0; i < 4; ++i) v[i] = to_number_in(d["box"][i], where, -1e7, 1e7);
    if (!(v[2] > v[0] && v[3] > v[1])) throw usage_error{where + " must have x1 > x0 and y1 > y0"};
    out.push_back(make_box(v[0], v[1], v[2], v[3]));
  }
  return out;
}

json box_json(const box& b) {
  return {out_number(b[0].x(), 5), out_number(b[0].y(), 5), out_number(b[2].x(), 5),
          out_number(b[2].y(), 5)};
}

int run_eval_boxes(const std::vector<std::string>& args) {
  CLI::App app{
      "Score the line-segment door detector on labelled photographs (door boxes, "
      "DoorDetect / MCIndoor JSON): box IoU matching, precision, recall, F1",
      "doorgeom eval boxes"};
  init_app(app);
  std::string dir, json_path, params_path, subset = "all", preset = "improved",
                                           max_pixels_text = std::to_string(default_max_pixels);
  double iou_threshold = 0.5;
  bool progress = false;
  app.add_option("DIR", dir, "directory of NAME.jpg|png photographs with NAME.json labels")
      ->required();
  app.add_option("--preset", preset, preset_help());
  app.add_option("--params", params_path,
                 "parameter file (schema doorgeom.line_door_params.v1, as for detect lines)");
  app.add_option("--iou", iou_threshold, "box IoU of a match, in (0, 1]");
  app.add_option("--subset", subset,
                 "all images, or every other one in name order (even: 1st, 3rd, ...; odd: 2nd, "
                 "4th, ...) to choose a rule on one half and report it on the other");
  app.add_option("--json", json_path, "write per-image matches and misses here");
  app.add_flag("--progress", progress, "a progress line on stderr also when not a terminal");
  add_max_pixels(app, max_pixels_text);
  if (!parse_args(app, args)) return 0;
  if (!(iou_threshold > 0 && iou_threshold <= 1)) throw usage_error{"--iou must be in (0, 1]"};
  if (subset != "all" && subset != "even" && subset != "odd")
    throw usage_error{"--subset must be all, even or odd, not '" + subset + "'"};
  const line_door_options opt =
      line_door_options_from(preset, app.count("--preset") > 0, params_path);
  const std::size_t max_pixels = parse_max_pixels(max_pixels_text);
  std::vector<fs::path> images;
  {
    const std::vector<fs::path> all = list_images(dir);
    for (std::size_t k = 0; k < all.size(); ++k)
      if (subset == "all" || (k % 2 == 0) == (subset == "even")) images.push_back(all[k]);
  }
  for (const auto& im : images)
    if (!fs::exists(sibling(im, ".json")))
      throw usage_error{sibling(im, ".json") + ": missing (the labels of " +
                        im.filename().string() + ")"};

  line_door_detector_workspace ws;
  line_door_result<float> result;
  detection_counts total;
  std::size_t rescuable = 0;
  json per_image = json::array();
  progress_line bar("eval boxes", progress);
  for (std::size_t k = 0; k < images.size(); ++k) {
    bar.update(k, images.size());
    const image<std::uint8_t> gray = read_gray(images[k], max_pixels);
    const std::vector<box> truth =
        read_door_boxes(sibling(images[k], ".json"), gray.width(), gray.height());
    detect_line_doors(image_view<const std::uint8_t>(gray.view()), opt.doors, opt.frontend, ws,
                      result);
    std::vector<box> found;
    for (const auto& d : result.doors) found.push_back(bounding_box(d.corners));
    const detection_result m = match_detections(found, truth, iou_threshold);
    total += m.counts;
    json misses = json::array();
    for (const std::size_t t : m.unmatched_truths) {
      // The rejected candidate that covers the missed door best: was the door found and then
      // thrown away, and by which rule?
      double best = 0;
      std::string reason = "none";
      for (std::size_t r = 0; r < result.rejected.size(); ++r) {
        const double v = iou(bounding_box(result.rejected[r].corners), truth[t]);
        if (v > best) best = v, reason = to_string(result.rejected_by[r]);
      }
      rescuable += best >= iou_threshold;
      misses.push_back({{"box", box_json(truth[t])},
                        {"best_rejected_iou", out_number(best, 3)},
                        {"rejected_by", best > 0 ? reason : "none"}});
    }
    json detections = json::array();
    for (std::size_t i = 0; i < found.size(); ++i) {
      double best = 0;
      for (const auto& t : truth) best = std::max(best, double(iou(found[i], t)));
      detections.push_back({{"box", box_json(found[i])},
                            {"confidence", out_number(result.doors[i].confidence, 4)},
                            {"best_iou", out_number(best, 3)}});
    }
    per_image.push_back({{"image", images[k].filename().string()},
                         {"doors", truth.size()},
                         {"tp", m.counts.true_positives},
                         {"fp", m.counts.false_positives},
                         {"fn", m.counts.false_negatives},
                         {"detections", detections},
                         {"misses", misses}});
  }
  bar.done();
  const prf s = total.scores();
  std::printf("doorgeom eval boxes: %s, %zu images (%s), preset %s, box IoU >= %.2f\n", dir.c_str(),
              images.size(), subset.c_str(), opt.preset.c_str(), iou_threshold);
  std::printf("TP %zu  FP %zu  FN %zu  P %.3f  R %.3f  F1 %.3f\n", total.true_positives,
              total.false_positives, total.false_negatives, s.precision, s.recall, s.f1);
  std::printf("missed doors with a rejected candidate at IoU >= %.2f: %zu of %zu\n", iou_threshold,
              rescuable, total.false_negatives);
  if (!json_path.empty()) {
    const json doc = {{"schema", "doorgeom.eval_boxes.v1"},
                      {"dataset", dir},
                      {"preset", opt.preset},
                      {"subset", subset},
                      {"iou", iou_threshold},
                      {"images", images.size()},
                      {"tp", total.true_positives},
                      {"fp", total.false_positives},
                      {"fn", total.false_negatives},
                      {"precision", out_number(s.precision)},
                      {"recall", out_number(s.recall)},
                      {"f1", out_number(s.f1)},
                      {"misses_with_rejected_candidate", rescuable},
                      {"per_image", per_image}};
    write_file_atomically(json_path, dump_json(doc, 1));
  }
  return 0;
}

const register_command reg_eval_segments{
    {"eval segments",
     "DIR [--preset improved|paper] [--smooth] [--distance PX] [--angle DEG] [--json OUT]",
     "LSD segments against hand-labelled ones (York Urban CSV): length-weighted recall and "
     "precision",
     run_eval_segments}};
const register_command reg_eval_boxes{
    {"eval boxes",
     "DIR [--preset improved|paper] [--params FILE] [--iou T] [--subset all|even|odd] "
     "[--json OUT]",
     "the line-segment door detector against door boxes on photographs (DoorDetect JSON)",
     run_eval_boxes}};

}  // namespace
}  // namespace doorgeom::tool
