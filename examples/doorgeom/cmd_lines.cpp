// SPDX-License-Identifier: BSD-3-Clause
// `doorgeom detect lines`: the monocular line-segment door detector (lsd-door-detection-indoor-
// vehicle) on one image file, with JSON output and an overlay picture.
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <doorgeom/detect/line_door_detector.hpp>

#include "cli.hpp"
#include "draw.hpp"
#include "image_io.hpp"
#include "json.hpp"
#include "line_door_options.hpp"
#include "output_file.hpp"

namespace doorgeom::tool {
namespace {

using clock_type = std::chrono::steady_clock;
double ms_since(clock_type::time_point t0) {
  return std::chrono::duration<double, std::milli>(clock_type::now() - t0).count();
}

json door_json(const line_door<float>& d) {
  json o;
  o["polygon"] = out_points(d.corners.begin(), d.corners.end());
  const std::pair<const char*, double> fields[] = {
      {"score", d.score},       {"confidence", d.confidence}, {"fill_ratio", d.fill_ratio},
      {"delta", d.delta},       {"lambda", d.lambda},         {"basic_score", d.basic},
      {"extra_score", d.extra}, {"aspect", d.aspect},         {"casing_step", d.casing_step},
      {"glazing", d.glazing}};
  for (const auto& f : fields) o[f.first] = out_number(f.second);
  o["left"] = out_segment(d.left);
  o["right"] = out_segment(d.right);
  o["head"] = out_segment(d.head);
  o["skirting_left"] = d.skirting_left ? out_segment(*d.skirting_left) : json(nullptr);
  o["skirting_right"] = d.skirting_right ? out_segment(*d.skirting_right) : json(nullptr);
  return o;
}

/// Draws the overlay into `out` (its temporary file; committed by the caller with the others):
/// segments blue, doors green with their head line red and skirting magenta, the rejected
/// candidates orange only when `rejected`; a legend, and each door's confidence as a label.
void draw_overlay(output_file& out, const loaded_image& img, const line_door_result<float>& r,
                  const std::vector<segment2f>& segments, bool rejected) {
  const std::string& path = out.path();
  canvas c(img.width, img.height);
  const auto rgb = to_rgb8(img);
  for (std::size_t i = 0; i < rgb.size(); ++i)  // dim the photo so the drawing stands out
    c.pixels[i] = static_cast<std::uint8_t>(rgb[i] * 3 / 5);
  for (const auto& s : segments) c.line(s.a.x(), s.a.y(), s.b.x(), s.b.y(), {90, 140, 255}, 1);
  if (rejected)
    for (const auto& d : r.rejected) c.polygon(d.corners, {255, 170, 0}, 1);
  for (const auto& d : r.doors) {
    c.fill_convex(d.corners, {0, 230, 80}, 0.25);
    c.polygon(d.corners, {0, 255, 90}, 3);
    c.line(d.head.a.x(), d.head.a.y(), d.head.b.x(), d.head.b.y(), {255, 40, 40}, 3);
    for (const auto* sk : {&d.skirting_left, &d.skirting_right})
      if (*sk) c.line((*sk)->a.x(), (*sk)->a.y(), (*sk)->b.x(), (*sk)->b.y(), {255, 0, 255}, 3);
  }
  if (!is_svg_path(path)) {
    const int scale = text_scale(c.height);
    char label[32];
    for (const auto& d : r.doors) {
      std::snprintf(label, sizeof label, "%.2f", d.confidence);
      c.label(static_cast<int>(d.corners[0].x()) + 3 * scale,
              static_cast<int>(d.corners[0].y()) + 3 * scale, label, {0, 255, 90}, scale);
    }
    std::vector<std::pair<tool::rgb, std::string>> legend = {{{90, 140, 255}, "line segments"},
                                                             {{0, 255, 90}, "doors (confidence)"},
                                                             {{255, 40, 40}, "head lines"},
                                                             {{255, 0, 255}, "skirting"}};
    if (rejected) legend.push_back({{255, 170, 0}, "rejected candidates"});
    c.legend(legend, scale);
    if (!write_png_rgb8(out.temp_path(), c.width, c.height, c.pixels.data()))
      throw io_error{"cannot write overlay " + path + ": " + std::strerror(errno)};
    return;
  }
  // SVG: the photo embedded as PNG, vector outlines on top.
  const std::string enc = base64(encode_png_rgb8(img.width, img.height, c.pixels.data()));
  std::ostringstream f;
  f << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
       "width=\""
    << img.width << "\" height=\"" << img.height << "\">\n<image width=\"" << img.width
    << "\" height=\"" << img.height << "\" xlink:href=\"data:image/png;base64," << enc << "\"/>\n";
  for (const auto& d : r.doors) {
    f << "<polygon fill=\"none\" stroke=\"#00ff5a\" stroke-width=\"2\" points=\"";
    for (const auto& p : d.corners) f << p.x() << ',' << p.y() << ' ';
    f << "\"><title>door score " << d.score << "</title></polygon>\n";
    char label[64];
    std::snprintf(label, sizeof label, "%.2f", d.confidence);
    f << "<text x=\"" << d.corners[0].x() + 3 << "\" y=\"" << d.corners[0].y() + 14
      << "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#00ff5a\">" << label << "</text>\n";
  }
  // The legend: one line per colour drawn.
  std::vector<std::pair<const char*, const char*>> legend = {{"#5a8cff", "line segments"},
                                                             {"#00ff5a", "doors (confidence)"},
                                                             {"#ff2828", "head lines"},
                                                             {"#ff00ff", "skirting"}};
  if (rejected) legend.emplace_back("#ffaa00", "rejected candidates");
  f << "<g font-family=\"sans-serif\" font-size=\"11\">\n<rect x=\"4\" y=\"4\" width=\"150\" "
       "height=\""
    << 8 + 14 * legend.size() << "\" fill=\"black\" fill-opacity=\"0.6\"/>\n";
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const std::size_t y = 16 + 14 * k;
    f << "<line x1=\"10\" y1=\"" << y - 4 << "\" x2=\"26\" y2=\"" << y - 4 << "\" stroke=\""
      << legend[k].first << "\" stroke-width=\"3\"/><text x=\"32\" y=\"" << y
      << "\" fill=\"white\">" << legend[k].second << "</text>\n";
  }
  f << "</g>\n</svg>\n";
  out.write(f.str());
}

int run_detect_lines(const std::vector<std::string>& args) {
  CLI::App app{
      "Doors in one camera image by the line-segment door model (lsd-door-detection: "
      "LSD, vertical pairs, head line, skirting); JSON on stdout or into --json",
      "doorgeom detect lines"};
  init_app(app);
  std::string image_path, json_path, overlay_path, params_path,
      preset = "improved", max_pixels_text = std::to_string(default_max_pixels);
  bool dump_params = false, rejected = false;
  app.add_option("IMAGE", image_path, "PNG, JPEG or PGM image (colour is converted to gray)");
  app.add_option("--json", json_path, "write the result here instead of stdout");
  app.add_option("--overlay", overlay_path,
                 "draw segments (blue), doors (green), head lines (red) and skirting (magenta): "
                 "SVG (with a legend and confidence labels) when the name ends in .svg, else PNG");
  app.add_flag("--rejected", rejected, "also draw the rejected candidates (orange) on the overlay");
  app.add_option("--preset", preset, preset_help());
  app.add_option("--params", params_path,
                 "parameter file (JSON, schema doorgeom.line_door_params.v1; docs/cli.md): its "
                 "preset, then each key overrides one field");
  app.add_flag("--dump-params", dump_params,
               "print the effective parameters as a --params file and exit (no IMAGE needed)");
  add_max_pixels(app, max_pixels_text);
  if (!parse_args(app, args)) return 0;
  const line_door_options opt =
      line_door_options_from(preset, app.count("--preset") > 0, params_path);
  if (dump_params) {
    write_stdout(dump_json(line_door_options_json(opt), 2));
    return 0;
  }
  if (image_path.empty()) throw usage_error{"IMAGE is required (see doorgeom detect lines --help)"};
  const std::size_t max_pixels = parse_max_pixels(max_pixels_text);

  const auto t_start = clock_type::now();
  loaded_image img;
  std::string error;
  if (!read_image(image_path, img, error, max_pixels)) throw usage_error{error};
  const auto gray = to_gray8(img);
  const double t_read = ms_since(t_start);

  line_door_detector_workspace ws;
  line_door_result<float> result;
  auto t0 = clock_type::now();
  ws.smoothed.resize(gray.width(), gray.height());
  ws.edges.resize(gray.width(), gray.height());
  gaussian_blur(gray.view(), ws.smoothed.view(), opt.frontend.blur, ws.blur);
  const double t_blur = ms_since(t0);
  t0 = clock_type::now();
  const image_view<const std::uint8_t> smoothed(ws.smoothed.view());
  ws.segments.clear();
  detect_line_segments(smoothed, opt.frontend.lsd, ws.lsd, ws.lsd_found);
  for (const auto& s : ws.lsd_found) ws.segments.push_back(s.segment);
  const double t_lsd = ms_since(t0);
  t0 = clock_type::now();
  line_door_edge_pass(smoothed, opt.frontend, ws);  // doorgeom's second pass (edge_quant)
  const double t_edge = ms_since(t0);
  t0 = clock_type::now();
  canny(smoothed, ws.edges.view(), opt.frontend.canny, ws.canny);
  const double t_canny = ms_since(t0);
  t0 = clock_type::now();
  detect_line_doors(ws.segments, image_view<const std::uint8_t>(ws.edges.view()), gray.width(),
                    gray.height(), opt.doors, ws.doors, result,
                    image_view<const std::uint8_t>(ws.smoothed.view()), &ws.edge_verticals);
  const double t_doors = ms_since(t0);

  json j;
  j["schema"] = "doorgeom.line_doors.v1";
  j["width"] = gray.width();
  j["height"] = gray.height();
  j["preset"] = opt.preset;
  j["doors"] = json::array();
  for (const auto& d : result.doors) j["doors"].push_back(door_json(d));
  j["rejected"] = json::array();
  for (std::size_t k = 0; k < result.rejected.size(); ++k)
    j["rejected"].push_back({{"reason", to_string(result.rejected_by[k])},
                             {"polygon", out_points(result.rejected[k].corners.begin(),
                                                    result.rejected[k].corners.end())},
                             {"score", out_number(result.rejected[k].score)}});
  j["stats"] = {{"segments", ws.segments.size()},
                {"verticals", result.vertical_segments},
                {"vertical_pairs", result.vertical_pairs},
                {"candidates", result.candidates}};
  const std::pair<const char*, double> times[] = {{"read", t_read},
                                                  {"smooth", t_blur},
                                                  {"lsd", t_lsd},
                                                  {"edge_pass", t_edge},
                                                  {"canny", t_canny},
                                                  {"doors", t_doors},
                                                  {"total", ms_since(t_start)}};
  j["timing_ms"] = json::object();
  for (const auto& t : times) j["timing_ms"][t.first] = out_number(t.second);

  // Every output goes to a temporary file first; all are renamed only when all are written.
  std::vector<output_file> outputs;
  if (!overlay_path.empty()) {
    outputs.emplace_back(overlay_path);
    draw_overlay(outputs.back(), img, result, ws.segments, rejected);
  }
  const std::string text = dump_json(j, 2);
  if (json_path.empty()) {
    write_stdout(text);
  } else {
    outputs.emplace_back(json_path);
    outputs.back().write(text);
  }
  for (auto& o : outputs) o.commit();
  return 0;
}

const register_command reg_detect_lines{
    {"detect lines",
     "IMAGE [--json OUT] [--overlay OUT.png|OUT.svg] [--rejected] [--preset improved|paper] "
     "[--params FILE] "
     "[--dump-params] [--max-pixels N]",
     "doors in one camera image by the line-segment door model (LSD + head line + skirting)",
     run_detect_lines}};

}  // namespace
}  // namespace doorgeom::tool
