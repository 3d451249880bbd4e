// SPDX-License-Identifier: BSD-3-Clause
// `doorgeom segments IMAGE [--csv OUT] [--overlay OUT.png] [--smooth] [--paper]`: LSD line segments
// (include/doorgeom/image/lsd.hpp) of a PNG/JPEG/PGM image, one per line
// `x1,y1,x2,y2,width,log_nfa` (input pixels, pixel centres at integers; log_nfa = -log10 NFA) on
// stdout or into OUT, and optionally an overlay picture.
//   --smooth  apply the 5x5 Gaussian low-pass of lsd-door-detection §3.2 first
//   --paper   the published LSD parameters exactly (segments end at pixel centres)
#include <cstdio>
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
  std::string input, csv, overlay;
  bool smooth = false, paper = false;
  std::size_t max_pixels = doorgeom::tool::default_max_pixels;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw usage_error{"segments: " + a + " needs a file name"};
      return args[++i];
    };
    if (a == "--csv")
      csv = value();
    else if (a == "--overlay")
      overlay = value();
    else if (a == "--smooth")
      smooth = true;
    else if (a == "--paper")
      paper = true;
    else if (a == "--max-pixels")
      max_pixels = doorgeom::tool::parse_max_pixels(value());
    else if (!a.empty() && a[0] == '-')
      throw usage_error{"segments: unknown option '" + a + "'"};
    else if (input.empty())
      input = a;
    else
      throw usage_error{"segments: more than one IMAGE given ('" + a + "')"};
  }
  if (input.empty())
    throw usage_error{
        "segments: missing IMAGE (usage: doorgeom segments IMAGE [--csv OUT] [--overlay OUT.png])"};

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
    for (const auto& s : segments)
      c.line(s.segment.a.x(), s.segment.a.y(), s.segment.b.x(), s.segment.b.y(), {255, 40, 40}, 1);
    outputs.emplace_back(overlay);
    if (!doorgeom::tool::write_png_rgb8(outputs.back().temp_path(), c.width, c.height,
                                        c.pixels.data()))
      throw doorgeom::tool::io_error{"cannot write " + overlay};
  }
  for (auto& o : outputs) o.commit();
  if (!csv.empty() || !overlay.empty())
    std::fprintf(stderr, "doorgeom segments: %zu segments in %s (%dx%d)\n", segments.size(),
                 input.c_str(), gray.width(), gray.height());
  return 0;
}

const doorgeom::tool::register_command reg{
    {"segments", "IMAGE [--csv OUT] [--overlay OUT.png] [--smooth] [--paper] [--max-pixels N]",
     "LSD line segments of an image: x1,y1,x2,y2,width,log_nfa per line", &run_segments}};

}  // namespace
