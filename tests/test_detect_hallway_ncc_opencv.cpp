// SPDX-License-Identifier: BSD-3-Clause
// doorgeom's NCC (profile/ncc.hpp, used by the hallway detector's registration) equals OpenCV's
// cv::matchTemplate(..., TM_CCOEFF_NORMED) on the same float images.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <doorgeom/core/random.hpp>
#include <doorgeom/profile/ncc.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_hallway_ncc_opencv {

namespace {
using namespace doorgeom;

TEST(DetectHallwayNccOpenCv, EqualsMatchTemplateCcoeffNormed) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    random_engine rng(seed);
    const int w = 90 + static_cast<int>(seed) * 7, h = 60, tw = 21, th = 13;
    cv::Mat img(h, w, CV_32F), tpl(th, tw, CV_32F);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        img.at<float>(y, x) =
            static_cast<float>(100 + 60 * std::sin(0.1 * x * seed) + rng.uniform(0.0, 40.0));
    img(cv::Rect(31, 17, tw, th)).copyTo(tpl);
    tpl = tpl * 0.7 + 20;  // exposure change
    cv::Mat ref;
    cv::matchTemplate(img, tpl, ref, cv::TM_CCOEFF_NORMED);
    const ncc_result r = ncc_match(image_view<const float>(img.ptr<float>(), w, h),
                                   image_view<const float>(tpl.ptr<float>(), tw, th));
    ASSERT_EQ(r.scores.width(), ref.cols);
    ASSERT_EQ(r.scores.height(), ref.rows);
    double worst = 0;
    for (int y = 0; y < ref.rows; ++y)
      for (int x = 0; x < ref.cols; ++x)
        worst = std::max(worst, std::fabs(double(r.scores(x, y)) - ref.at<float>(y, x)));
    EXPECT_LT(worst, 2e-4) << "seed " << seed;
    cv::Point best;
    cv::minMaxLoc(ref, nullptr, nullptr, nullptr, &best);
    EXPECT_EQ(r.x, best.x);
    EXPECT_EQ(r.y, best.y);
  }
}

}  // namespace

}  // namespace test_detect_hallway_ncc_opencv
