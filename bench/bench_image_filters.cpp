// SPDX-License-Identifier: BSD-3-Clause
// Gaussian 5x5 (the lsd-door paper's low-pass) and Canny (50/150, 3x3, L1 and L2) on the
// procedural 640x320 / 640x480 images of bench_image_lsd.cpp, doorgeom against cv::GaussianBlur
// and cv::Canny (single-threaded OpenCV). Args: width, height, kind (0 synthetic, 1 textured),
// and for Canny l2 (0/1).
#include <benchmark/benchmark.h>

#include <doorgeom/image/canny.hpp>
#include <doorgeom/image/gaussian.hpp>

#include "image_scenes.hpp"

#ifdef DOORGEOM_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace {

using namespace doorgeom;

image<std::uint8_t> filter_scene(const benchmark::State& state) {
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
  return test_scenes::quads(p).img;
}

void gauss_sizes(benchmark::internal::Benchmark* b) {
  b->Args({640, 320, 0})->Args({640, 480, 0})->Unit(benchmark::kMicrosecond);
}
void canny_sizes(benchmark::internal::Benchmark* b) {
  for (int l2 : {0, 1}) b->Args({640, 320, 1, l2})->Args({640, 480, 1, l2});
  b->Unit(benchmark::kMicrosecond);
}

void bm_gaussian5_doorgeom(benchmark::State& state) {
  const auto img = filter_scene(state);
  image<std::uint8_t> out(img.width(), img.height());
  gaussian_workspace ws;
  for (auto _ : state) {
    gaussian_blur<std::uint8_t>(img.view(), out.view(), gaussian_params{}, ws);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(bm_gaussian5_doorgeom)->Apply(gauss_sizes);

void bm_canny_doorgeom(benchmark::State& state) {
  const auto img = filter_scene(state);
  image<std::uint8_t> out(img.width(), img.height());
  canny_workspace ws;
  canny_params p;
  p.l2_gradient = state.range(3) != 0;
  for (auto _ : state) {
    canny(img.view(), out.view(), p, ws);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(bm_canny_doorgeom)->Apply(canny_sizes);

#ifdef DOORGEOM_HAVE_OPENCV
const int single_thread_filters = [] {
  cv::setNumThreads(1);
  return 1;
}();

void bm_gaussian5_opencv(benchmark::State& state) {
  const auto img = filter_scene(state);
  const cv::Mat m(img.height(), img.width(), CV_8UC1, const_cast<std::uint8_t*>(img.data()));
  cv::Mat out;
  for (auto _ : state) {
    cv::GaussianBlur(m, out, cv::Size(5, 5), 0.0);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(bm_gaussian5_opencv)->Apply(gauss_sizes);

void bm_canny_opencv(benchmark::State& state) {
  const auto img = filter_scene(state);
  const cv::Mat m(img.height(), img.width(), CV_8UC1, const_cast<std::uint8_t*>(img.data()));
  cv::Mat out;
  const bool l2 = state.range(3) != 0;
  for (auto _ : state) {
    cv::Canny(m, out, 50, 150, 3, l2);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(bm_canny_opencv)->Apply(canny_sizes);
#endif

}  // namespace
