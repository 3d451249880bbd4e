// SPDX-License-Identifier: BSD-3-Clause
// Line-door detector stages on segment input (paper 1 §3.3-3.6): merging, fill ratio, and the
// whole search from segments + edges. A corridor-like frame is built by hand: doors along both
// walls, broken verticals, clutter segments, an edge image drawn from the segments.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <doorgeom/core/random.hpp>
#include <doorgeom/detect/line_door_detector.hpp>

namespace dg = doorgeom;
using seg = dg::segment<double>;

namespace {
struct corridor_frame {
  int w, h;
  std::vector<seg> segments;
  dg::image<std::uint8_t> edges;

  corridor_frame(int w_, int h_, std::uint64_t seed, int clutter) : w(w_), h(h_), edges(w_, h_, 0) {
    dg::random_engine rng(seed);
    const double sx = w / 640.0, sy = h / 480.0;
    for (int k = 0; k < 4; ++k) {  // four doors, verticals broken in two
      const double x0 = (40 + 150 * k) * sx, x1 = x0 + 90 * sx, yt = (60 + 10 * k) * sy,
                   yb = 420 * sy;
      add(seg(x0, yt, x0, 0.5 * (yt + yb) - 3));
      add(seg(x0 + 0.4, 0.5 * (yt + yb) + 3, x0 + 0.4, yb));
      add(seg(x1, yt, x1, yb));
      add(seg(x0 + 5, yt, x1 - 5, yt));
      add(seg(x0 - 40 * sx, yb, x0 - 2, yb));
      add(seg(x1 + 2, yb, x1 + 40 * sx, yb));
    }
    for (int k = 0; k < clutter; ++k) {
      const double x = rng.uniform(0.0, double(w)), y = rng.uniform(0.0, double(h));
      const double a = rng.uniform(0.0, 3.141592653589793), l = rng.uniform(5.0, 60.0);
      add(seg(x, y, x + l * std::cos(a), y + l * std::sin(a)));
    }
  }
  void add(const seg& s) {
    segments.push_back(s);
    const int n = static_cast<int>(std::ceil(dg::length(s))) + 1;
    for (int k = 0; k <= n; ++k) {
      const auto p = s.a + (s.b - s.a) * (double(k) / n);
      const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
      if (x >= 0 && y >= 0 && x < w && y < h) edges(x, y) = 255;
    }
  }
};

void bm_merge_collinear(benchmark::State& state) {
  const corridor_frame f(640, 480, 1, static_cast<int>(state.range(0)));
  dg::merge_workspace ws;
  std::vector<seg> out;
  for (auto _ : state) {
    dg::merge_collinear(f.segments, dg::merge_params{}, ws, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["segments"] = double(f.segments.size());
  state.counters["merged"] = double(out.size());
}
BENCHMARK(bm_merge_collinear)->RangeMultiplier(4)->Range(64, 4096);

void bm_merge_collinear_brute_force(benchmark::State& state) {
  const corridor_frame f(640, 480, 1, static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(dg::merge_collinear_brute_force(f.segments).data());
  state.counters["segments"] = double(f.segments.size());
}
BENCHMARK(bm_merge_collinear_brute_force)->RangeMultiplier(4)->Range(64, 4096);

void bm_fill_ratio(benchmark::State& state) {
  const corridor_frame f(640, 480, 1, 0);
  const dg::image_view<const std::uint8_t> e(f.edges.view());
  const seg head(50, 60, 120, 60), lv(40, 60, 40, 420), rv(130, 60, 130, 420);
  for (auto _ : state) benchmark::DoNotOptimize(dg::fill_ratio(head, lv, rv, e).ratio);
}
BENCHMARK(bm_fill_ratio);

void bm_detect_line_doors_from_segments(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const corridor_frame f(w, h, 2, 300);
  dg::line_door_workspace<double> ws;
  dg::line_door_result<double> r;
  const dg::image_view<const std::uint8_t> e(f.edges.view());
  for (auto _ : state) {
    dg::detect_line_doors(f.segments, e, w, h, dg::line_door_params::paper(), ws, r);
    benchmark::DoNotOptimize(r.doors.data());
  }
  state.counters["segments"] = double(f.segments.size());
  state.counters["doors"] = double(r.doors.size());
}
BENCHMARK(bm_detect_line_doors_from_segments)->Args({640, 320})->Args({640, 480});
}  // namespace

// ---- The whole pipeline on rendered corridor frames, per stage, beside OpenCV's LSD alone. ----
#include <doorgeom/synth/corridor_views.hpp>
#ifdef DOORGEOM_HAVE_OPENCV
#include <opencv2/imgproc.hpp>
#endif

namespace {
const dg::image<std::uint8_t>& corridor_gray(int height) {
  static dg::image<std::uint8_t> g480, g320;
  auto& g = height == 480 ? g480 : g320;
  if (g.empty()) {
    dg::synth::render_options opt;
    opt.depth = opt.labels = opt.segments = false;
    g = dg::synth::render(dg::synth::presets::corridor_door_views(2026, height == 480 ? 8 : 7), opt)
            .gray;
  }
  return g;
}

enum stage { smooth, lsd, canny, doors, total, edge_pass };  // edge_pass: doorgeom's 2nd LSD
void bm_line_door_pipeline(benchmark::State& state) {
  const auto& g = corridor_gray(static_cast<int>(state.range(0)));
  const auto which = static_cast<stage>(state.range(1));
  const dg::image_view<const std::uint8_t> v(g.view());
  const auto params = dg::line_door_params{};
  const dg::line_door_frontend_params fp;
  dg::line_door_detector_workspace ws;
  dg::line_door_result<float> r;
  dg::detect_line_doors(v, params, fp, ws, r);  // warm the workspace; fills smoothed/edges/segments
  const dg::image_view<const std::uint8_t> smoothed(ws.smoothed.view());
  for (auto _ : state) {
    switch (which) {
      case smooth:
        dg::gaussian_blur(v, ws.smoothed.view(), fp.blur, ws.blur);
        break;
      case lsd:
        dg::detect_line_segments(smoothed, fp.lsd, ws.lsd, ws.lsd_found);
        benchmark::DoNotOptimize(ws.lsd_found.data());
        break;
      case canny:
        dg::canny(smoothed, ws.edges.view(), fp.canny, ws.canny);
        break;
      case doors:
        dg::detect_line_doors(ws.segments, dg::image_view<const std::uint8_t>(ws.edges.view()),
                              g.width(), g.height(), params, ws.doors, r, smoothed,
                              &ws.edge_verticals);
        break;
      case total:
        dg::detect_line_doors(v, params, fp, ws, r);
        break;
      case edge_pass:
        dg::line_door_edge_pass(smoothed, fp, ws);
        break;
    }
    benchmark::ClobberMemory();
  }
  static const char* names[] = {"smooth", "lsd", "canny", "doors", "total", "edge pass"};
  state.SetLabel(names[which]);
  state.counters["segments"] = double(ws.segments.size());
  state.counters["doors"] = double(r.doors.size());
}
BENCHMARK(bm_line_door_pipeline)
    ->ArgsProduct({{320, 480}, {smooth, lsd, canny, doors, total, edge_pass}})
    ->Unit(benchmark::kMillisecond);

#ifdef DOORGEOM_HAVE_OPENCV
void bm_opencv_lsd_alone(benchmark::State& state) {
  const auto& g = corridor_gray(static_cast<int>(state.range(0)));
  const cv::Mat m(g.height(), g.width(), CV_8UC1, const_cast<std::uint8_t*>(g.data()));
  auto lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
  std::vector<cv::Vec4f> lines;
  for (auto _ : state) {
    lsd->detect(m, lines);
    benchmark::DoNotOptimize(lines.data());
  }
  state.SetLabel("opencv LSD alone (peer)");
  state.counters["segments"] = double(lines.size());
}
BENCHMARK(bm_opencv_lsd_alone)->Arg(320)->Arg(480)->Unit(benchmark::kMillisecond);
#endif
}  // namespace
