// SPDX-License-Identifier: BSD-3-Clause
// `doorgeom segments IMAGE [--csv OUT] [--overlay OUT.png|OUT.svg] [--smooth] [--preset P]`: LSD
// line segments (include/doorgeom/image/lsd.hpp) of a PNG/JPEG/PGM image, one per line
// `x1,y1,x2,y2,width,log_nfa` (input pixels, pixel centres at integers; log_nfa = -log10 NFA) on
// stdout or into OUT, and optionally an overlay picture (docs/cli.md).
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <doorgeom/image/gaussian.hpp>
#include <doorgeom/image/lsd.hpp>

#include "cli.hpp"
#include "draw.hpp"
#include "image_io.hpp"
#include "output_file.hpp"

namespace {

using doorgeom::tool::usage_error;

int run_segments(const std::vector<std::string>& args) {
  CLI::App app{
      "LSD line segments of an image, one per line x1,y1,x2,y2,width,log_nfa (input "
      "pixels, pixel centres at integers; log_nfa = -log10 NFA)",
      "doorgeom segments"};
  doorgeom::tool::init_app(app);
  std::string input, csv, overlay,
      preset = "improved", max_pixels_text = std::to_string(doorgeom::tool::default_max_pixels);
  bool smooth = false;
  app.add_option("IMAGE", input, "PNG, JPEG or PGM image (colour is converted to gray)")
      ->required();
  app.add_option("--csv", csv, "write the segments here instead of stdout");
  app.add_option("--overlay", overlay,
                 "draw the segments on the dimmed image: SVG when the name ends in .svg, else PNG");
  app.add_flag("--smooth", smooth,
               "apply the 5x5 Gaussian low-pass of lsd-door-detection §3.2 first");
  app.add_option("--preset", preset,
                 "LSD parameters: improved (doorgeom's defaults) or paper (the published LSD "
                 "exactly; segments end at pixel centres)");
  doorgeom::tool::add_max_pixels(app, max_pixels_text);
  if (!doorgeom::tool::parse_args(app, args)) return 0;
  doorgeom::tool::check_preset(preset);
  const bool paper = preset == "paper";
  const std::size_t max_pixels = doorgeom::tool::parse_max_pixels(max_pixels_text);

  doorgeom::tool::loaded_image file;
  std::string error;
  if (!doorgeom::tool::read_image(input, file, error, max_pixels))
    throw usage_error{error};  // read_image names the file and the reason
  doorgeom::image<std::uint8_t> gray = doorgeom::tool::to_gray8(file);
  if (smooth)
    gray = doorgeom::gaussian_blur<std::uint8_t>(gray.view(), doorgeom::gaussian_params{});

  const doorgeom::lsd_params params =
      paper ? doorgeom::lsd_params::paper() : doorgeom::lsd_params{};
  const auto segments = doorgeom::detect_line_segments<std::uint8_t>(gray.view(), params);

  std::string text;
  char line[200];
  for (const auto& s : segments) {
    std::snprintf(line, sizeof line, "%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", s.segment.a.x(),
                  s.segment.a.y(), s.segment.b.x(), s.segment.b.y(), s.width, s.log_nfa);
    text += line;
  }
  // Outputs go to temporary files and are renamed together at the end (nothing half-written).
  std::vector<doorgeom::tool::output_file> outputs;
  if (!csv.empty()) {
    outputs.emplace_back(csv);
    outputs.back().write(text);
  } else {
    doorgeom::tool::write_stdout(text);
  }
  if (!overlay.empty()) {
    doorgeom::tool::canvas c(gray.width(), gray.height());
    for (int y = 0; y < gray.height(); ++y)
      for (int x = 0; x < gray.width(); ++x) {
        const auto v = static_cast<std::uint8_t>(gray(x, y) / 2 + 64);  // dimmed background
        c.put(x, y, {v, v, v});
      }
    outputs.emplace_back(overlay);
    if (doorgeom::tool::is_svg_path(overlay)) {
      // SVG: the dimmed image embedded as PNG, one vector line per segment on top.
      std::ostringstream f;
      f << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
        << "width=\"" << c.width << "\" height=\"" << c.height << "\">\n<image width=\"" << c.width
        << "\" height=\"" << c.height << "\" xlink:href=\"data:image/png;base64,"
        << doorgeom::tool::base64(
               doorgeom::tool::encode_png_rgb8(c.width, c.height, c.pixels.data()))
        << "\"/>\n<g stroke=\"#ff2828\" stroke-width=\"1\">\n";
      for (const auto& s : segments)
        f << "<line x1=\"" << s.segment.a.x() << "\" y1=\"" << s.segment.a.y() << "\" x2=\""
          << s.segment.b.x() << "\" y2=\"" << s.segment.b.y() << "\"/>\n";
      f << "</g>\n</svg>\n";
      outputs.back().write(f.str());
    } else {
      for (const auto& s : segments)
        c.line(s.segment.a.x(), s.segment.a.y(), s.segment.b.x(), s.segment.b.y(), {255, 40, 40},
               1);
      if (!doorgeom::tool::write_png_rgb8(outputs.back().temp_path(), c.width, c.height,
                                          c.pixels.data()))
        throw doorgeom::tool::io_error{"cannot write " + overlay};
    }
  }
  for (auto& o : outputs) o.commit();
  if (!csv.empty() || !overlay.empty())
    std::fprintf(stderr, "doorgeom segments: %zu segments in %s (%dx%d)\n", segments.size(),
                 input.c_str(), gray.width(), gray.height());
  return 0;
}

const doorgeom::tool::register_command reg{
    {"segments",
     "IMAGE [--csv OUT] [--overlay OUT.png|OUT.svg] [--smooth] [--preset improved|paper] "
     "[--max-pixels N]",
     "LSD line segments of an image: x1,y1,x2,y2,width,log_nfa per line", &run_segments}};

}  // namespace
