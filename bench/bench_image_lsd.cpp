// SPDX-License-Identifier: BSD-3-Clause
// Line segment detectors side by side on procedural 640x320 and 640x480 images ("synthetic":
// anti-aliased quads, noise 2; "textured": the same with a +-25 texture and noise 3):
// doorgeom LSD, OpenCV's LineSegmentDetector, and (with opencv_contrib) FastLineDetector and
// EdgeDrawing/EDLines. Counters: segments, segment-level precision/recall against the quads' edges
// (2 px, 2 deg; eval/segment_metrics.hpp). Single-threaded OpenCV (cv::setNumThreads(1)).
// Args: width, height, kind (0 synthetic, 1 textured).
#include <benchmark/benchmark.h>

#include <vector>

#include <doorgeom/eval/segment_metrics.hpp>
#include <doorgeom/image/lsd.hpp>

#include "image_scenes.hpp"

#ifdef DOORGEOM_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#if __has_include(<opencv2/ximgproc.hpp>)
#include <opencv2/ximgproc.hpp>
#define DOORGEOM_BENCH_HAVE_XIMGPROC 1
#endif
#endif

namespace {

using namespace doorgeom;

test_scenes::scene bench_scene(const benchmark::State& state) {
  test_scenes::scene_params p;
  p.width = static_cast<int>(state.range(0));
  p.height = static_cast<int>(state.range(1));
  p.seed = 2024;
  if (state.range(2) == 0) {
    p.noise_sigma = 2;
  } else {
    p.texture = 25;
    p.noise_sigma = 3;
  }
  return test_scenes::quads(p);
}

void report(benchmark::State& state, const test_scenes::scene& sc,
            const std::vector<segment2f>& found) {
  const auto m = match_segments(sc.truth, found);
  state.counters["segments"] = static_cast<double>(found.size());
  state.counters["precision"] = m.precision();
  state.counters["recall"] = m.recall();
  state.SetLabel(state.range(2) == 0 ? "synthetic" : "textured");
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int kind : {0, 1}) {
    b->Args({640, 320, kind});
    b->Args({640, 480, kind});
  }
  b->Unit(benchmark::kMillisecond);
}

void bm_lsd_doorgeom(benchmark::State& state) {
  const auto sc = bench_scene(state);
  lsd_workspace ws;
  std::vector<lsd_segment> segs;
  std::size_t n = 0;
  for (auto _ : state) {
    detect_line_segments<std::uint8_t>(sc.img.view(), lsd_params{}, ws, segs);
    n = segs.size();
    benchmark::DoNotOptimize(n);
  }
  std::vector<segment2f> found;
  for (const auto& s : segs) found.push_back(s.segment);
  report(state, sc, found);
}
BENCHMARK(bm_lsd_doorgeom)->Apply(sizes);

#ifdef DOORGEOM_HAVE_OPENCV
const int single_thread = [] {
  cv::setNumThreads(1);
  return 1;
}();

cv::Mat as_mat(const image<std::uint8_t>& img) {
  return cv::Mat(img.height(), img.width(), CV_8UC1, const_cast<std::uint8_t*>(img.data())).clone();
}

std::vector<segment2f> to_segments(const std::vector<cv::Vec4f>& lines) {
  std::vector<segment2f> out;
  for (const auto& l : lines) out.emplace_back(l[0], l[1], l[2], l[3]);
  return out;
}

void bm_lsd_opencv(benchmark::State& state) {
  const auto sc = bench_scene(state);
  const cv::Mat m = as_mat(sc.img);
  auto det = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
  std::vector<cv::Vec4f> lines;
  for (auto _ : state) {
    det->detect(m, lines);
    benchmark::DoNotOptimize(lines.data());
  }
  report(state, sc, to_segments(lines));
}
BENCHMARK(bm_lsd_opencv)->Apply(sizes);

#ifdef DOORGEOM_BENCH_HAVE_XIMGPROC
void bm_fld_opencv(benchmark::State& state) {
  const auto sc = bench_scene(state);
  const cv::Mat m = as_mat(sc.img);
  auto det = cv::ximgproc::createFastLineDetector();
  std::vector<cv::Vec4f> lines;
  for (auto _ : state) {
    det->detect(m, lines);
    benchmark::DoNotOptimize(lines.data());
  }
  report(state, sc, to_segments(lines));
}
BENCHMARK(bm_fld_opencv)->Apply(sizes);

void bm_edlines_opencv(benchmark::State& state) {
  const auto sc = bench_scene(state);
  const cv::Mat m = as_mat(sc.img);
  auto ed = cv::ximgproc::createEdgeDrawing();
  std::vector<cv::Vec4f> lines;
  for (auto _ : state) {
    ed->detectEdges(m);
    ed->detectLines(lines);
    benchmark::DoNotOptimize(lines.data());
  }
  report(state, sc, to_segments(lines));
}
BENCHMARK(bm_edlines_opencv)->Apply(sizes);
#endif
#endif

}  // namespace
