// SPDX-License-Identifier: BSD-3-Clause
// NCC template search (profile/ncc.hpp) against cv::matchTemplate(TM_CCOEFF_NORMED), single-
// threaded OpenCV, on the windows the hallway detector searches per frame pair: the coarse level
// (160x120 frame, 32x112 strip, every x, +-2 rows), the fine level (640x480 frame, 128x464 strip,
// an 11 x 17 window) and an exhaustive full-resolution search (the report's, 640x480 frame,
// 128x464 strip, every x, +-8 rows). Args: kind (0 coarse, 1 fine, 2 exhaustive).
#include <benchmark/benchmark.h>

#include <doorgeom/core/random.hpp>
#include <doorgeom/profile/ncc.hpp>

#ifdef DOORGEOM_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace {

using namespace doorgeom;

struct ncc_case {
  image<float> img, templ;
  ncc_params p;
};

ncc_case make_case(int kind) {
  const int w = kind == 0 ? 160 : 640, h = kind == 0 ? 120 : 480;
  const int tw = kind == 0 ? 32 : 128, th = kind == 0 ? 112 : 464;
  ncc_case c;
  c.img.resize(w, h);
  random_engine rng(7);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      c.img(x, y) = static_cast<float>(120 + 40 * std::sin(0.05 * x) * std::cos(0.04 * y) +
                                       rng.uniform(0.0, 20.0));
  c.templ.resize(tw, th);
  const int ty = (h - th) / 2;
  for (int y = 0; y < th; ++y)
    for (int x = 0; x < tw; ++x) c.templ(x, y) = c.img(x + w / 3, y + ty);
  c.p.subpixel = false;
  if (kind == 1) {
    c.p.min_x = w / 3 - 5;
    c.p.max_x = w / 3 + 5;
    c.p.min_y = ty - 8;
    c.p.max_y = ty + 8;
  } else {
    c.p.min_y = std::max(0, ty - (kind == 0 ? 2 : 8));
    c.p.max_y = ty + (kind == 0 ? 2 : 8);
  }
  return c;
}

void kinds(benchmark::internal::Benchmark* b) {
  b->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
}

void bm_ncc_doorgeom(benchmark::State& state) {
  const ncc_case c = make_case(static_cast<int>(state.range(0)));
  ncc_workspace ws;
  ncc_result out;
  for (auto _ : state) {
    ncc_match(c.img.view(), c.templ.view(), c.p, ws, out);
    benchmark::DoNotOptimize(out.score);
  }
  state.counters["positions"] = static_cast<double>(out.scores.width() * out.scores.height());
}
BENCHMARK(bm_ncc_doorgeom)->Apply(kinds);

#ifdef DOORGEOM_HAVE_OPENCV
void bm_ncc_opencv(benchmark::State& state) {
  const ncc_case c = make_case(static_cast<int>(state.range(0)));
  cv::setNumThreads(1);
  const int x1 = c.p.max_x < 0 ? c.img.width() - c.templ.width() : c.p.max_x;
  // the same window: the image part the positions cover
  const cv::Rect roi(c.p.min_x, c.p.min_y, x1 - c.p.min_x + c.templ.width(),
                     c.p.max_y - c.p.min_y + c.templ.height());
  const cv::Mat img(c.img.height(), c.img.width(), CV_32F, const_cast<float*>(c.img.data()));
  const cv::Mat tpl(c.templ.height(), c.templ.width(), CV_32F, const_cast<float*>(c.templ.data()));
  const cv::Mat win = img(roi);
  cv::Mat res;
  for (auto _ : state) {
    cv::matchTemplate(win, tpl, res, cv::TM_CCOEFF_NORMED);
    double best;
    cv::Point at;
    cv::minMaxLoc(res, nullptr, &best, nullptr, &at);
    benchmark::DoNotOptimize(best);
  }
  state.counters["positions"] = static_cast<double>(res.cols * res.rows);
}
BENCHMARK(bm_ncc_opencv)->Apply(kinds);
#endif

}  // namespace
