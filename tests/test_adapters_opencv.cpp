// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <doorgeom/adapters/opencv.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_adapters_opencv {

namespace dg = doorgeom;

TEST(adapters_opencv, gray8_view_is_zero_copy) {
  cv::Mat m(7, 5, CV_8UC1);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      m.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(10 * y + x);
  const auto v = dg::view_of<std::uint8_t>(m);
  EXPECT_EQ(v.width(), 5);
  EXPECT_EQ(v.height(), 7);
  EXPECT_EQ(v.data(), m.data);
  EXPECT_EQ(v(3, 4), 43);
}

TEST(adapters_opencv, roi_keeps_the_parent_stride) {
  cv::Mat big(20, 30, CV_32FC1, cv::Scalar(0));
  big.at<float>(5, 7) = 3.5f;
  cv::Mat roi = big(cv::Rect(4, 3, 10, 8));
  const auto v = dg::view_of<float>(roi);
  EXPECT_EQ(v.stride(), 30);
  EXPECT_EQ(v(3, 2), 3.5f);
  auto w = dg::mutable_view_of<float>(roi);
  w(0, 0) = 9.f;
  EXPECT_EQ(big.at<float>(3, 4), 9.f);
}

TEST(adapters_opencv, wrong_type_or_channels_throws_naming_the_type) {
  cv::Mat rgb(4, 4, CV_8UC3);
  try {
    (void)dg::view_of<std::uint8_t>(rgb);
    FAIL() << "expected doorgeom::invalid_argument";
  } catch (const dg::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("CV_8UC1"), std::string::npos) << e.what();
  }
  cv::Mat f(4, 4, CV_32FC1);
  EXPECT_THROW((void)dg::view_of<std::uint16_t>(f), std::invalid_argument);
  EXPECT_THROW((void)dg::colour_view_of(f), dg::invalid_argument);
  EXPECT_THROW((void)dg::cloud_view_of(rgb), dg::invalid_argument);
}

TEST(adapters_opencv, empty_mat_gives_empty_view) {
  const cv::Mat m;
  EXPECT_TRUE(dg::view_of<float>(m).empty());
  EXPECT_TRUE(dg::colour_view_of(m).empty());
  EXPECT_TRUE(dg::cloud_view_of(m).empty());
}

TEST(adapters_opencv, bgr_colour_view_reads_red_correctly) {
  cv::Mat m(2, 3, CV_8UC3, cv::Scalar(10, 20, 30));  // B=10 G=20 R=30
  const auto v = dg::colour_view_of(m);
  EXPECT_EQ(v.red(1, 1), 30);
  EXPECT_EQ(v.green(1, 1), 20);
  EXPECT_EQ(v.blue(1, 1), 10);
}

TEST(adapters_opencv, cloud_from_32fc3_is_organized) {
  cv::Mat m(3, 4, CV_32FC3, cv::Scalar(0, 0, 0));
  m.at<cv::Vec3f>(2, 1) = cv::Vec3f(1.f, 2.f, 3.f);
  const auto c = dg::cloud_view_of(m);
  EXPECT_TRUE(c.is_organized());
  EXPECT_EQ(c.width(), 4u);
  EXPECT_EQ(c.height(), 3u);
  EXPECT_EQ(c.at(std::size_t(1), std::size_t(2)), Eigen::Vector3f(1, 2, 3));
}

TEST(adapters_opencv, to_mat_round_trip_shares_pixels) {
  dg::image<std::uint16_t> img(6, 4, 7);
  cv::Mat m = dg::to_mat(img.view());
  EXPECT_EQ(m.type(), CV_16UC1);
  EXPECT_EQ(m.ptr<std::uint16_t>(), img.data());
  m.at<std::uint16_t>(3, 5) = 99;
  EXPECT_EQ(img(5, 3), 99);
  EXPECT_TRUE(dg::to_mat(dg::image_view<const float>()).empty());
}

}  // namespace test_adapters_opencv
