// SPDX-License-Identifier: BSD-3-Clause
// The image front end against OpenCV 4.6: LSD against cv::LineSegmentDetector on real photographs
// (York Urban, when ../shared/data is present) and on procedural scenes; Canny against cv::Canny;
// Gaussian against cv::GaussianBlur.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#if __has_include(<opencv2/imgcodecs.hpp>)
#include <opencv2/imgcodecs.hpp>
#define DOORGEOM_TEST_HAVE_IMGCODECS 1
#endif

#include <doorgeom/eval/segment_metrics.hpp>
#include <doorgeom/image/canny.hpp>
#include <doorgeom/image/gaussian.hpp>
#include <doorgeom/image/lsd.hpp>
#include <doorgeom/synth/presets.hpp>
#include <doorgeom/synth/render.hpp>

#include "image_scenes.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_opencv {

using namespace doorgeom;

namespace {

cv::Mat as_mat(const image<std::uint8_t>& img) {
  return cv::Mat(img.height(), img.width(), CV_8UC1, const_cast<std::uint8_t*>(img.data())).clone();
}

std::vector<segment2f> cv_lsd(const cv::Mat& gray) {
  static cv::Ptr<cv::LineSegmentDetector> det = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
  std::vector<cv::Vec4f> lines;
  det->detect(gray, lines);
  std::vector<segment2f> out;
  for (const auto& l : lines) out.emplace_back(l[0], l[1], l[2], l[3]);
  return out;
}

std::vector<segment2f> dg_lsd(const cv::Mat& gray, lsd_workspace& ws) {
  const image_view<const std::uint8_t> v(gray.ptr<std::uint8_t>(), gray.cols, gray.rows,
                                         static_cast<std::ptrdiff_t>(gray.step1()));
  std::vector<lsd_segment> found;
  detect_line_segments<std::uint8_t>(v, lsd_params{}, ws, found);
  std::vector<segment2f> out;
  for (const auto& s : found) out.push_back(s.segment);
  return out;
}

std::vector<segment2f> read_york_truth(const std::string& path) {
  std::vector<segment2f> out;
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);  // header x1,y1,x2,y2
  while (std::getline(f, line)) {
    float a, b, c, d;
    if (std::sscanf(line.c_str(), "%f,%f,%f,%f", &a, &b, &c, &d) == 4) out.emplace_back(a, b, c, d);
  }
  return out;
}

}  // namespace

TEST(image_lsd_opencv, york_urban_recall_at_least_opencv_lsd) {
#ifndef DOORGEOM_TEST_HAVE_IMGCODECS
  GTEST_SKIP() << "OpenCV imgcodecs not available: cannot read the York Urban JPEGs";
#else
  const std::filesystem::path dir =
      std::filesystem::path(DOORGEOM_SHARED_DATA_DIR) / "york-urban-train";
  if (!std::filesystem::is_directory(dir))
    GTEST_SKIP() << "York Urban data not found at " << dir << " (optional real-data check)";
  std::vector<std::filesystem::path> images;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".jpg") images.push_back(e.path());
  std::sort(images.begin(), images.end());
  ASSERT_FALSE(images.empty());
  lsd_workspace ws;
  segment_coverage_result rec_cv, rec_dg;
  std::size_t n_cv = 0, n_dg = 0;
  for (const auto& path : images) {
    const cv::Mat gray = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(gray.empty()) << path;
    std::string truth_path = path.string();
    truth_path.replace(truth_path.size() - 4, 4, "_lines.csv");
    const auto truth = read_york_truth(truth_path);
    const auto a = cv_lsd(gray);
    const auto b = dg_lsd(gray, ws);
    const auto ra = segment_coverage(truth, a), rb = segment_coverage(truth, b);
    rec_cv.covered_length += ra.covered_length;
    rec_cv.total_length += ra.total_length;
    rec_dg.covered_length += rb.covered_length;
    rec_dg.total_length += rb.total_length;
    n_cv += a.size();
    n_dg += b.size();
  }
  std::printf(
      "York Urban (%zu images): recall doorgeom %.4f (%zu segments) vs OpenCV LSD %.4f (%zu)\n",
      images.size(), rec_dg.ratio(), n_dg, rec_cv.ratio(), n_cv);
  EXPECT_GE(rec_dg.ratio(), rec_cv.ratio());
  EXPECT_LE(static_cast<double>(n_dg), 1.5 * static_cast<double>(n_cv));
#endif
}

TEST(image_lsd_opencv, procedural_scenes_precision_and_recall_at_least_opencv_lsd) {
  // 4 variants x 12 seeds: clean, noisy (sigma 8), blurred (7x7, sigma 2), textured + noise 3.
  // The figures are pooled over the 48 images (micro-averaged), per-variant figures printed.
  segment_match_result all_cv, all_dg;
  lsd_workspace ws;
  const char* names[4] = {"clean", "noise", "blur", "texture"};
  for (int variant = 0; variant < 4; ++variant) {
    segment_match_result m_cv, m_dg;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      test_scenes::scene_params sp;
      sp.seed = seed * 7 + static_cast<std::uint64_t>(variant);
      if (variant == 1) sp.noise_sigma = 8;
      if (variant == 3) {
        sp.texture = 25;
        sp.noise_sigma = 3;
      }
      const auto sc = test_scenes::quads(sp);
      cv::Mat m = as_mat(sc.img);
      if (variant == 2) cv::GaussianBlur(m, m, cv::Size(7, 7), 2.0);
      m_cv += match_segments(sc.truth, cv_lsd(m));
      m_dg += match_segments(sc.truth, dg_lsd(m, ws));
    }
    std::printf("procedural %-7s: doorgeom P %.4f R %.4f (%zu) vs OpenCV LSD P %.4f R %.4f (%zu)\n",
                names[variant], m_dg.precision(), m_dg.recall(), m_dg.detections, m_cv.precision(),
                m_cv.recall(), m_cv.detections);
    EXPECT_GE(m_dg.precision(), m_cv.precision()) << names[variant];
    if (variant != 1)
      EXPECT_GE(m_dg.recall(), m_cv.recall()) << names[variant];
    else
      EXPECT_GE(m_dg.recall(), m_cv.recall() - 0.05) << names[variant];
    all_cv += m_cv;
    all_dg += m_dg;
  }
  std::printf("procedural pooled : doorgeom P %.4f R %.4f vs OpenCV LSD P %.4f R %.4f\n",
              all_dg.precision(), all_dg.recall(), all_cv.precision(), all_cv.recall());
  EXPECT_GE(all_dg.precision(), all_cv.precision());
  // Pooled recall: at most 0.5% below. The known shortfall is the heavy-noise variant, where
  // OpenCV smooths more than the published algorithm (it blurs, then resamples bilinearly) and
  // fragments less; doorgeom keeps the published sigma_scale (see docs/image.md).
  EXPECT_GE(all_dg.recall(), all_cv.recall() - 0.005);
}

TEST(image_lsd_opencv, corridor_lines_precision_and_recall_against_opencv_lsd) {
  // The synthetic corridor_lines preset (lsd-door-detection §4 conditions), 100 frames rendered at
  // half resolution (320x240 / 320x160, to keep the suite fast), each in three variants: as
  // rendered (blur 0.7 px, noise 2), with extra noise (sigma 6) and with extra blur (7x7,
  // sigma 1.5). Ground truth: the visible feature edges of contrast >= 5 levels, >= 10 px long.
  // Segment match: 2 px / 2 deg (eval/segment_metrics.hpp). Figures pooled per variant.
  synth::render_options opt;
  opt.depth = false;
  opt.labels = false;
  const char* names[3] = {"rendered", "noise+6", "blur1.5"};
  segment_match_result m_cv[3], m_dg[3];
  lsd_workspace ws;
  gaussian_workspace gws;
  for (std::size_t index = 0; index < 100; ++index) {
    const auto frame =
        synth::render(synth::scaled(synth::presets::corridor_lines(11, index), 0.5), opt);
    std::vector<segment2f> truth;
    for (const auto& t : frame.truth.segments)
      if (t.contrast >= 5 && length(t.seg) >= 10) truth.push_back(t.seg.cast<float>());
    random_engine rng(1000 + index);
    for (int v = 0; v < 3; ++v) {
      image<std::uint8_t> img = frame.gray;
      if (v == 1)
        for (int y = 0; y < img.height(); ++y)
          for (int x = 0; x < img.width(); ++x)
            img(x, y) = static_cast<std::uint8_t>(
                std::clamp(std::lround(img(x, y) + rng.normal(0.0, 6.0)), 0L, 255L));
      if (v == 2) gaussian_blur<std::uint8_t>(frame.gray.view(), img.view(), {7, 1.5}, gws);
      const cv::Mat m = as_mat(img);
      m_cv[v] += match_segments(truth, cv_lsd(m));
      m_dg[v] += match_segments(truth, dg_lsd(m, ws));
    }
  }
  segment_match_result all_cv, all_dg;
  for (int v = 0; v < 3; ++v) {
    std::printf(
        "corridor_lines %-8s: doorgeom P %.4f R %.4f (%zu) vs OpenCV LSD P %.4f R %.4f (%zu)\n",
        names[v], m_dg[v].precision(), m_dg[v].recall(), m_dg[v].detections, m_cv[v].precision(),
        m_cv[v].recall(), m_cv[v].detections);
    EXPECT_GE(m_dg[v].precision(), m_cv[v].precision()) << names[v];
    all_cv += m_cv[v];
    all_dg += m_dg[v];
  }
  std::printf("corridor_lines pooled  : doorgeom P %.4f R %.4f vs OpenCV LSD P %.4f R %.4f\n",
              all_dg.precision(), all_dg.recall(), all_cv.precision(), all_cv.recall());
  EXPECT_GE(all_dg.precision(), all_cv.precision());
  // Recall at least OpenCV LSD's in every variant (the bar). Measured with the default
  // preset: +2.2 / +0.8 / +1.2 points; the paper preset (|g| moments, ends at the extreme pixels'
  // centres) and the former default (extension 0.5) do not reach it on the noisy variant (see
  // docs/image.md).
  for (int v = 0; v < 3; ++v) EXPECT_GE(m_dg[v].recall(), m_cv[v].recall()) << names[v];
  EXPECT_GE(all_dg.recall(), all_cv.recall());
}

TEST(image_lsd_opencv, canny_agrees_with_cv_canny) {
  canny_workspace ws;
  for (int variant = 0; variant < 3; ++variant)
    for (bool l2 : {false, true}) {
      test_scenes::scene_params sp;
      sp.seed = 40 + static_cast<std::uint64_t>(variant);
      sp.noise_sigma = variant == 0 ? 0.0 : 4.0;
      sp.texture = variant == 2 ? 25.0 : 0.0;
      const auto sc = test_scenes::quads(sp);
      canny_params p;
      p.low_threshold = 40;
      p.high_threshold = 120;
      p.l2_gradient = l2;
      image<std::uint8_t> ours(sc.img.width(), sc.img.height());
      canny(sc.img.view(), ours.view(), p, ws);
      cv::Mat theirs;
      cv::Canny(as_mat(sc.img), theirs, p.low_threshold, p.high_threshold, 3, l2);
      std::size_t same = 0, edges_both = 0, edges_any = 0;
      for (int y = 0; y < sc.img.height(); ++y)
        for (int x = 0; x < sc.img.width(); ++x) {
          const bool a = ours(x, y) != 0, b = theirs.at<std::uint8_t>(y, x) != 0;
          same += a == b ? 1 : 0;
          edges_both += a && b ? 1 : 0;
          edges_any += a || b ? 1 : 0;
        }
      const double agree = static_cast<double>(same) / static_cast<double>(sc.img.view().size());
      const double jaccard = static_cast<double>(edges_both) /
                             static_cast<double>(std::max<std::size_t>(1, edges_any));
      std::printf("canny variant %d %s: pixel agreement %.5f, edge IoU %.4f\n", variant,
                  l2 ? "L2" : "L1", agree, jaccard);
      EXPECT_GE(agree, 0.99);
      EXPECT_GE(jaccard, 0.95);
    }
}

TEST(image_lsd_opencv, gaussian_agrees_with_cv_gaussian_blur) {
  const auto sc = test_scenes::quads({});
  for (int k : {3, 5, 7}) {
    image<std::uint8_t> ours = gaussian_blur<std::uint8_t>(sc.img.view(), {k, 0.0});
    cv::Mat theirs;
    cv::GaussianBlur(as_mat(sc.img), theirs, cv::Size(k, k), 0.0);
    int worst = 0;
    for (int y = 0; y < sc.img.height(); ++y)
      for (int x = 0; x < sc.img.width(); ++x)
        worst = std::max(worst, std::abs(int(ours(x, y)) - int(theirs.at<std::uint8_t>(y, x))));
    // 3 and 5 taps: doorgeom's exact small-integer path, bit-identical. 7 taps: the general Q8
    // path, which truncates each horizontal tap product (+-1 grey level).
    if (k <= 5)
      EXPECT_EQ(worst, 0) << "ksize " << k;
    else
      EXPECT_LE(worst, 1) << "ksize " << k;
  }
  image<float> f(sc.img.width(), sc.img.height());
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) f(x, y) = sc.img(x, y);
  const auto ours = gaussian_blur<float>(f.view(), {9, 2.5});
  cv::Mat src(f.height(), f.width(), CV_32FC1, f.data()), theirs;
  cv::GaussianBlur(src, theirs, cv::Size(9, 9), 2.5);
  float worst = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x)
      worst = std::max(worst, std::abs(ours(x, y) - theirs.at<float>(y, x)));
  EXPECT_LE(worst, 1e-3f);
}

}  // namespace test_image_lsd_opencv
