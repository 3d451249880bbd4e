// SPDX-License-Identifier: BSD-3-Clause
// RGB + depth door detector (detect/rgbd_door_detector.hpp): each stage and the whole detector on
// open_doors_rgbd frames (600x400, monocular depth), with a workspace (no allocation per frame);
// beside them OpenCV's LSD alone on the detector's two gradient images (the speed goal:
// the whole detector faster than that).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include <doorgeom/detect/rgbd_door_detector.hpp>
#include <doorgeom/synth.hpp>
#ifdef DOORGEOM_HAVE_OPENCV
#include <opencv2/imgproc.hpp>
#endif

using namespace doorgeom;

namespace {

struct frames {
  std::vector<synth::frame> f;
  frames() {
    // even indices are 600x400
    for (std::size_t i = 0; i < 8; i += 2)
      f.push_back(synth::render(synth::presets::open_doors_rgbd(1, i)));
  }
  interleaved_view<const std::uint8_t> rgb(std::size_t k) const {
    const auto& fr = f[k % f.size()];
    return {reinterpret_cast<const std::uint8_t*>(fr.rgb.data()), fr.rgb.width(), fr.rgb.height(),
            3};
  }
  image_view<const float> depth(std::size_t k) const { return f[k % f.size()].depth.view(); }
};

const frames& data() {
  static const frames d;
  return d;
}

// The front end's state after one frame, for the later stages.
struct warm {
  rgbd_door_workspace ws;
  rgbd_door_result out;
  rgbd_door_params p;
  double s = 1;
  explicit warm(std::size_t k) {
    detect_rgbd_doors<float>(data().rgb(k), data().depth(k), p, ws, out);
    s = rgbd_px_scale(data().rgb(k).width(), data().rgb(k).height());
  }
};

void bm_rgbd_gradient_images(benchmark::State& st) {
  warm w(0);
  for (auto _ : st) {
    smoothed_depth<float>(data().depth(0), w.p.frontend, w.ws.frontend);
    gradient_images(w.p.frontend, w.ws.frontend);
    benchmark::DoNotOptimize(w.ws.frontend.depth_edges.data());
  }
}
BENCHMARK(bm_rgbd_gradient_images)->Unit(benchmark::kMillisecond);

void bm_rgbd_lines_colour(benchmark::State& st) {
  warm w(0);
  for (auto _ : st) {
    extract_lines(w.ws.frontend.colour_edges.view(), w.p.frontend, w.s, w.ws.frontend,
                  w.out.colour_lines);
    benchmark::DoNotOptimize(w.out.colour_lines.vertical.data());
  }
  st.counters["lines"] =
      double(w.out.colour_lines.vertical.size() + w.out.colour_lines.horizontal.size());
}
BENCHMARK(bm_rgbd_lines_colour)->Unit(benchmark::kMillisecond);

void bm_rgbd_lines_depth(benchmark::State& st) {
  warm w(0);
  for (auto _ : st) {
    extract_lines(w.ws.frontend.depth_edges.view(), w.p.frontend, w.s, w.ws.frontend,
                  w.out.depth_lines);
    benchmark::DoNotOptimize(w.out.depth_lines.vertical.data());
  }
}
BENCHMARK(bm_rgbd_lines_depth)->Unit(benchmark::kMillisecond);

void bm_rgbd_models_and_validation(benchmark::State& st) {
  warm w(0);
  for (auto _ : st) {
    group_edges(w.ws.frontend.depth.view(), w.out.depth_lines, w.p.edges, w.s, w.out.top_edges,
                w.out.left_edges, w.out.right_edges);
    construct_models(w.out.depth_lines, w.out.colour_lines, w.out.top_edges, w.out.left_edges,
                     w.out.right_edges, w.p.model, w.s, w.p.max_models, w.ws.models);
    std::size_t kept = 0;
    for (const rgbd_door& m : w.ws.models)
      kept +=
          geometric_validation(m.polygon, w.p.validation, w.s) &&
          edge_validation(w.ws.frontend.depth.view(), m, w.p.edges, w.p.validation, w.s, true) &&
          rectangle_validation(m.polygon, w.out.depth_lines, w.out.top_edges, w.out.left_edges,
                               w.out.right_edges, w.p.validation, w.s);
    benchmark::DoNotOptimize(kept);
  }
  st.counters["models"] = double(w.ws.models.size());
}
BENCHMARK(bm_rgbd_models_and_validation)->Unit(benchmark::kMicrosecond);

void bm_rgbd_detector(benchmark::State& st) {
  const rgbd_door_params p = st.range(0) ? rgbd_door_params{} : rgbd_door_params::paper();
  rgbd_door_workspace ws;
  rgbd_door_result out;
  std::size_t k = 0, doors = 0;
  for (auto _ : st) {
    detect_rgbd_doors<float>(data().rgb(k), data().depth(k), p, ws, out);
    doors += out.doors.size();
    ++k;
  }
  st.counters["doors_per_frame"] = benchmark::Counter(double(doors) / double(k));
  st.SetLabel(st.range(0) ? "improved" : "paper");
}
BENCHMARK(bm_rgbd_detector)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

#ifdef DOORGEOM_HAVE_OPENCV
// OpenCV's LSD (LSD_REFINE_STD) alone on the detector's colour and depth gradient images.
void bm_opencv_lsd_on_both_gradient_images(benchmark::State& st) {
  std::vector<image<std::uint8_t>> edges;
  for (std::size_t k = 0; k < data().f.size(); ++k) {
    warm w(k);
    edges.push_back(w.ws.frontend.colour_edges);
    edges.push_back(w.ws.frontend.depth_edges);
  }
  auto lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
  std::vector<cv::Vec4f> lines;
  std::size_t k = 0, n = 0;
  for (auto _ : st) {
    for (int i = 0; i < 2; ++i) {
      const image<std::uint8_t>& e = edges[(2 * k + i) % edges.size()];
      const cv::Mat m(e.height(), e.width(), CV_8UC1, const_cast<std::uint8_t*>(e.data()));
      lsd->detect(m, lines);
      n += lines.size();
    }
    ++k;
  }
  st.counters["segments_per_frame"] = double(n) / double(k);
}
BENCHMARK(bm_opencv_lsd_on_both_gradient_images)->Unit(benchmark::kMillisecond);
#endif

}  // namespace
