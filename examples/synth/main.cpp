// SPDX-License-Identifier: BSD-3-Clause
// doorgeom-synth: write a synthetic door dataset with exact ground truth.
//
// usage: doorgeom-synth --preset NAME --out DIR [--count N] [--seed S] [--start K]
//                       [--pcd binary|ascii|none] [--overlay] [--noise-free] [--progress]
//        doorgeom-synth --contact-sheet FILE.png [--seed S]
//        doorgeom-synth --list
// (`doorgeom-synth --help` lists every option with its default; docs/cli.md.)
//
// Per frame K (6 digits) it writes into DIR: K_rgb.png, K_gray.png, K_depth.png (16-bit, mm,
// 0 = missing), K_depth.pfm (float metres, NaN = missing), K_cloud.pcd (organized, depth camera
// frame, with rgb when the depth is registered to the colour image), K_label.png (surface class),
// K_instance.png (16-bit object id), K_truth.json; in scenes with people also K_mask.png (255 on
// the people's pixels, else 0: the mask `doorgeom teach` reads); with --overlay also K_overlay.png
// (the image with its ground truth drawn on it). DIR/dataset.json lists the frames. The same
// preset, seed, start and count always give byte-identical files. File formats: docs/synth.md.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <sys/stat.h>

#include <CLI/CLI.hpp>

#include <doorgeom/io/pcd_write.hpp>
#include <doorgeom/synth.hpp>

#include "dataset.hpp"
#include "draw.hpp"
#include "image_io.hpp"
#include "output_file.hpp"
#include "progress.hpp"

namespace {

using namespace doorgeom;
namespace ds = doorgeom::synth;

// Every file is written under a temporary name and renamed when complete (tool::output_file),
// with every write checked: a failed run leaves no half-written file.
template <class Writer>
bool write_atomically(const std::string& path, Writer&& writer) {
  try {
    tool::output_file f(path);
    if (!writer(f.temp_path())) return false;
    f.commit();
    return true;
  } catch (const tool::io_error&) {
    return false;
  }
}

bool write_file(const std::string& path, const std::string& data) {
  try {
    tool::write_file_atomically(path, data);
    return true;
  } catch (const tool::io_error&) {
    return false;
  }
}

tool::rgb edge_colour(ds::edge_kind k) {
  switch (k) {
    case ds::edge_kind::door_frame_outer:
      return {0, 200, 255};
    case ds::edge_kind::door_frame_inner:
      return {0, 255, 120};
    case ds::edge_kind::door_leaf:
      return {255, 220, 0};
    case ds::edge_kind::glass:
      return {120, 160, 255};
    case ds::edge_kind::handle:
      return {255, 255, 255};
    case ds::edge_kind::skirting:
      return {255, 120, 0};
    case ds::edge_kind::wall_junction:
      return {160, 160, 160};
    case ds::edge_kind::distractor:
      return {255, 40, 40};
    case ds::edge_kind::window:
      return {255, 80, 200};
    case ds::edge_kind::furniture:
      return {220, 0, 255};
  }
  return {255, 255, 255};
}

/// The colour image (or gray) with the ground truth drawn on it, scaled by `scale`.
tool::canvas overlay(const ds::frame& f, double scale) {
  const int w = std::max(1, static_cast<int>(std::lround(f.camera.width * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(f.camera.height * scale)));
  tool::canvas c(w, h);
  const int fw = f.rgb.width(), fh = f.rgb.height();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // box filter over the source pixels covered by this pixel
      const int x0 = static_cast<int>(x / scale),
                x1 = std::min(fw, std::max(x0 + 1, static_cast<int>((x + 1) / scale)));
      const int y0 = static_cast<int>(y / scale),
                y1 = std::min(fh, std::max(y0 + 1, static_cast<int>((y + 1) / scale)));
      int r = 0, g = 0, b = 0, n = 0;
      for (int yy = y0; yy < y1; ++yy)
        for (int xx = x0; xx < x1; ++xx) {
          const ds::rgb8 p = f.rgb(xx, yy);
          r += p.r;
          g += p.g;
          b += p.b;
          ++n;
        }
      n = std::max(n, 1);
      c.put(x, y,
            {static_cast<std::uint8_t>(r / n), static_cast<std::uint8_t>(g / n),
             static_cast<std::uint8_t>(b / n)});
    }
  auto scaled = [&](const polygon<double>& p) {
    polygon<double> q;
    for (const auto& v : p)
      q.emplace_back((v.x() + 0.5) * scale - 0.5, (v.y() + 0.5) * scale - 0.5);
    return q;
  };
  for (const ds::segment_truth& s : f.truth.segments)
    c.line((s.seg.a.x() + 0.5) * scale - 0.5, (s.seg.a.y() + 0.5) * scale - 0.5,
           (s.seg.b.x() + 0.5) * scale - 0.5, (s.seg.b.y() + 0.5) * scale - 0.5,
           edge_colour(s.kind), 1);
  for (const ds::door_truth& d : f.truth.doors) {
    if (d.leaf_pixels + d.frame_pixels == 0) continue;
    c.polygon(scaled(d.doorway_px), {0, 255, 0}, 2);
    if (d.has_leaf && d.open) c.fill_convex(scaled(d.leaf_px), {255, 220, 0}, 0.3);
    if (d.has_handle && d.handle_bbox_px[2] > d.handle_bbox_px[0]) {
      polygon<double> hb{{d.handle_bbox_px[0], d.handle_bbox_px[1]},
                         {d.handle_bbox_px[2], d.handle_bbox_px[1]},
                         {d.handle_bbox_px[2], d.handle_bbox_px[3]},
                         {d.handle_bbox_px[0], d.handle_bbox_px[3]}};
      c.polygon(scaled(hb), {255, 255, 255}, 1);
    }
  }
  for (const ds::distractor_truth& d : f.truth.distractors)
    if (d.pixels > 0) c.fill_convex(scaled(d.outline_px), {255, 0, 0}, 0.25);
  for (const ds::part_truth& p : f.truth.parts)
    if (p.pixels > 0) c.fill_convex(scaled(p.front_px), {220, 0, 255}, 0.3);
  return c;
}

/// Depth as a false-colour picture (near = warm, far = cold, missing = black), scaled to w x h.
tool::canvas depth_picture(const ds::frame& f, int w, int h, double zmax) {
  tool::canvas c(w, h);
  const int dw = f.depth.width(), dh = f.depth.height();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int sx = std::min(dw - 1, x * dw / w), sy = std::min(dh - 1, y * dh / h);
      const float z = f.depth(sx, sy);
      if (!std::isfinite(z)) continue;
      const double t = std::clamp(double(z) / zmax, 0.0, 1.0);
      const double r = std::clamp(1.5 - std::abs(4 * t - 1), 0.0, 1.0),
                   g = std::clamp(1.5 - std::abs(4 * t - 2), 0.0, 1.0),
                   b = std::clamp(1.5 - std::abs(4 * t - 3), 0.0, 1.0);
      c.put(x, y,
            {static_cast<std::uint8_t>(255 * r), static_cast<std::uint8_t>(255 * g),
             static_cast<std::uint8_t>(255 * b)});
    }
  return c;
}

void blit(tool::canvas& dst, const tool::canvas& src, int ox, int oy) {
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) {
      const std::uint8_t* p = &src.pixels[3 * (static_cast<std::size_t>(y) * src.width + x)];
      dst.put(ox + x, oy + y, {p[0], p[1], p[2]});
    }
}

int contact_sheet(const std::string& path, std::uint64_t seed) {
  // one row per preset: two frames with ground truth, then the depth of the second
  const int cell_w = 256, cell_h = 192, pad = 4;
  std::vector<std::string> names;  // the papers' presets and the approach, not their variants
  for (const auto& e : ds::presets::registry())
    if (!e.variant_of) names.emplace_back(e.name);
  names.resize(std::min<std::size_t>(names.size(), 6));  // one row of `picks` each
  const std::size_t picks[6][2] = {
      {0, 1}, {0, 1}, {1, 3 * 7 + 2}, {0, 6}, {4 * 16 + 15, 2 * 16 + 15}, {8, 19}};
  tool::canvas sheet(3 * (cell_w + pad) + pad,
                     static_cast<int>(names.size()) * (cell_h + pad) + pad, {32, 32, 32});
  ds::render_options opt;
  opt.noise_free =
      true;  // clean pictures (and a small PNG); the depth column keeps holes and range limits
  for (std::size_t r = 0; r < names.size(); ++r) {
    for (int k = 0; k < 2; ++k) {
      const ds::shot sh = ds::presets::make(names[r], seed, picks[r][k]);
      const ds::frame f = ds::render(sh, opt);
      const double scale =
          std::min(double(cell_w) / f.camera.width, double(cell_h) / f.camera.height);
      const tool::canvas ov = overlay(f, scale);
      const int ox = pad + k * (cell_w + pad) + (cell_w - ov.width) / 2;
      const int oy = pad + static_cast<int>(r) * (cell_h + pad) + (cell_h - ov.height) / 2;
      blit(sheet, ov, ox, oy);
      if (k == 1) {
        const tool::canvas dp = depth_picture(f, ov.width, ov.height, 6.0);
        blit(sheet, dp, pad + 2 * (cell_w + pad) + (cell_w - ov.width) / 2, oy);
      }
    }
  }
  if (!write_atomically(path, [&](const std::string& tmp) {
        return tool::write_png_rgb8(tmp, sheet.width, sheet.height, sheet.pixels.data());
      })) {
    std::fprintf(stderr, "doorgeom-synth: cannot write %s\n", path.c_str());
    return 1;
  }
  std::printf("wrote %s (%dx%d)\n", path.c_str(), sheet.width, sheet.height);
  return 0;
}

/// mkdir -p
bool make_dirs(const std::string& path) {
  for (std::size_t i = 1; i <= path.size(); ++i) {
    if (i < path.size() && path[i] != '/') continue;
    const std::string part = path.substr(0, i);
    if (mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) return false;
  }
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Write a synthetic door dataset with exact ground truth (docs/synth.md): per frame "
      "K_rgb.png, K_gray.png, K_depth.png, K_depth.pfm, K_cloud.pcd, K_label.png, "
      "K_instance.png, K_truth.json, and DIR/dataset.json",
      "doorgeom-synth"};
  app.option_defaults()->always_capture_default();
  std::string preset, out_dir, sheet, pcd = "binary";
  std::uint64_t count = 1, seed = 0, start = 0;
  bool overlay_files = false, noise_free = false, list = false, progress = false;
  app.add_option("--preset", preset, "scene preset (--list names them; docs/synth.md)");
  app.add_option("--out", out_dir, "directory to write (created when missing)");
  app.add_option("--count", count, "number of frames");
  app.add_option("--seed", seed,
                 "scene seed: the same preset, seed, start and count give byte-identical files");
  app.add_option("--start", start, "index of the first frame");
  app.add_option("--pcd", pcd, "point-cloud files: binary, ascii or none");
  app.add_flag("--overlay", overlay_files, "also write K_overlay.png (the ground truth drawn)");
  app.add_flag("--noise-free", noise_free, "render without sensor noise");
  app.add_option("--contact-sheet", sheet,
                 "instead of a dataset: one PNG with two frames and a depth image of every preset");
  app.add_flag("--list", list, "print the preset names and exit");
  app.add_flag("--progress", progress,
               "a progress line on stderr also when it is not a terminal (one per tenth)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "doorgeom-synth: %s (see doorgeom-synth --help)\n", e.what());
    return 2;
  }
  if (list) {
    for (const auto& n : ds::presets::names()) std::printf("%s\n", n.c_str());
    return 0;
  }
  if (!sheet.empty()) return contact_sheet(sheet, seed);
  if (preset.empty() || out_dir.empty()) {
    std::fprintf(stderr,
                 "doorgeom-synth: --preset and --out are required (see doorgeom-synth "
                 "--help)\n");
    return 2;
  }
  const auto& names = ds::presets::names();
  if (std::find(names.begin(), names.end(), preset) == names.end()) {
    std::fprintf(stderr, "doorgeom-synth: unknown preset %s (see --list)\n", preset.c_str());
    return 2;
  }
  if (pcd != "binary" && pcd != "ascii" && pcd != "none") {
    std::fprintf(stderr, "doorgeom-synth: --pcd must be binary, ascii or none\n");
    return 2;
  }
  if (!make_dirs(out_dir)) {
    std::fprintf(stderr, "doorgeom-synth: cannot create %s\n", out_dir.c_str());
    return 2;
  }
  ds::render_options opt;
  opt.noise_free = noise_free;
  tool::json index = {{"schema", "doorgeom-synth-dataset/1"},
                      {"preset", preset},
                      {"seed", seed},
                      {"start", start},
                      {"count", count},
                      {"noise_free", noise_free},
                      {"pcd", pcd},
                      {"frames", tool::json::array()}};
  tool::progress_line bar("doorgeom-synth", progress);
  for (std::uint64_t k = start; k < start + count; ++k) {
    const ds::frame f =
        ds::render(ds::presets::make(preset, seed, static_cast<std::size_t>(k)), opt);
    char stem[32];
    std::snprintf(stem, sizeof(stem), "%06llu", static_cast<unsigned long long>(k));
    const std::string base = out_dir + "/" + stem;
    bool ok = true;
    ok = ok && write_atomically(base + "_rgb.png", [&](const std::string& tmp) {
           return tool::write_png_rgb8(tmp, f.rgb.width(), f.rgb.height(),
                                       reinterpret_cast<const std::uint8_t*>(f.rgb.data()));
         });
    ok = ok && write_atomically(base + "_gray.png", [&](const std::string& tmp) {
           return tool::write_png_gray8(tmp, f.gray.view());
         });
    ok = ok && write_atomically(base + "_depth.png", [&](const std::string& tmp) {
           return tool::write_png_gray16(tmp, synth_tool::depth_to_mm(f.depth).view());
         });
    ok = ok && write_file(base + "_depth.pfm", synth_tool::pfm_string(f.depth));
    ok = ok && write_atomically(base + "_label.png", [&](const std::string& tmp) {
           return tool::write_png_gray8(tmp, f.label.view());
         });
    ok = ok && write_atomically(base + "_instance.png", [&](const std::string& tmp) {
           return tool::write_png_gray16(tmp, f.instance.view());
         });
    if (!f.person_mask.empty())
      ok = ok && write_atomically(base + "_mask.png", [&](const std::string& tmp) {
             return tool::write_png_gray8(tmp, f.person_mask.view());
           });
    if (pcd != "none") {
      const bool registered =
          f.depth.width() == f.rgb.width() && f.depth.height() == f.rgb.height();
      ok = ok && write_atomically(base + "_cloud.pcd", [&](const std::string& tmp) {
             try {
               write_pcd(
                   tmp, f.cloud.view(), pcd == "ascii" ? pcd_format::ascii : pcd_format::binary,
                   registered ? reinterpret_cast<const std::uint8_t*>(f.rgb.data()) : nullptr);
               return true;
             } catch (const doorgeom::invalid_argument&) {
               return false;
             }
           });
    }
    ok = ok && write_file(base + "_truth.json", synth_tool::truth_json(f.truth));
    if (overlay_files) {
      const tool::canvas c = overlay(f, 1.0);
      ok = ok && write_atomically(base + "_overlay.png", [&](const std::string& tmp) {
             return tool::write_png_rgb8(tmp, c.width, c.height, c.pixels.data());
           });
    }
    if (!ok) {
      std::fprintf(stderr, "doorgeom-synth: cannot write frame %s in %s\n", stem, out_dir.c_str());
      return 2;
    }
    index["frames"].push_back(stem);
    bar.update(static_cast<std::size_t>(k - start + 1), static_cast<std::size_t>(count));
  }
  bar.done();
  if (!write_file(out_dir + "/dataset.json", tool::dump_json(index, -1))) {
    std::fprintf(stderr, "doorgeom-synth: cannot write %s/dataset.json\n", out_dir.c_str());
    return 2;
  }
  std::printf("wrote %llu %s frames to %s\n", static_cast<unsigned long long>(count),
              preset.c_str(), out_dir.c_str());
  return 0;
}
