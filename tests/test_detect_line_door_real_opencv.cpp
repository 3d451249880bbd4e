// SPDX-License-Identifier: BSD-3-Clause
// The line-door detector on real photographs: ../shared/data/mcindoor-doors-dev (DoorDetect /
// MCIndoor20000 subset, Arduengo et al. 2019; frontal indoor doors, axis-aligned door boxes).
// A detected polygon is compared through its bounding box (box IoU >= 0.5). Skips when the folder
// is absent. The figures are printed for the README; the floors guard against regressions.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include <doorgeom/detect/line_door_detector.hpp>
#include <doorgeom/eval/detection_metrics.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_line_door_real_opencv {

namespace dg = doorgeom;
namespace fs = std::filesystem;

namespace {
// The boxes of the "door" entries: {"door": [{"box": [x0, y0, x1, y1]}, ...]}.
std::vector<dg::quad<double>> door_boxes(const fs::path& json) {
  std::ifstream f(json);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  std::vector<dg::quad<double>> out;
  const auto door = text.find("\"door\"");
  if (door == std::string::npos) return out;
  // Hand-parsed (std::regex trips GCC 12's -Wmaybe-uninitialized under sanitizers at -O1).
  auto end = text.find('[', door);  // the door array runs to its matching ']'
  for (int depth = 0; end < text.size(); ++end) {
    depth += text[end] == '[' ? 1 : text[end] == ']' ? -1 : 0;
    if (depth == 0) break;
  }
  for (auto at = text.find("\"box\"", door); at != std::string::npos && at < end;
       at = text.find("\"box\"", at + 5)) {
    const char* c = text.c_str() + text.find('[', at) + 1;
    double v[4];
    for (double& x : v) {
      char* next = nullptr;
      x = std::strtod(c, &next);
      c = next;
      while (*c == ',' || *c == ' ') ++c;
    }
    out.push_back({{{v[0], v[1]}, {v[2], v[1]}, {v[2], v[3]}, {v[0], v[3]}}});
  }
  return out;
}
dg::quad<double> bounding_box(const dg::quad<float>& q) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& p : q) {
    x0 = std::min(x0, double(p.x())), x1 = std::max(x1, double(p.x()));
    y0 = std::min(y0, double(p.y())), y1 = std::max(y1, double(p.y()));
  }
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

dg::detection_counts run(const fs::path& dir, const dg::line_door_params& p,
                         const dg::line_door_frontend_params& fp, std::size_t& images) {
  dg::detection_counts total;
  dg::line_door_detector_workspace ws;
  dg::line_door_result<float> r;
  images = 0;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".jpg" || e.path().extension() == ".png") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& img_path : files) {
    const cv::Mat gray = cv::imread(img_path.string(), cv::IMREAD_GRAYSCALE);
    if (gray.empty()) continue;
    auto json = img_path;
    json.replace_extension(".json");
    const auto truth = door_boxes(json);
    const dg::image_view<const std::uint8_t> v(gray.ptr<std::uint8_t>(), gray.cols, gray.rows,
                                               static_cast<std::ptrdiff_t>(gray.step[0]));
    dg::detect_line_doors(v, p, fp, ws, r);
    std::vector<dg::quad<double>> det;
    for (const auto& d : r.doors) det.push_back(bounding_box(d.corners));
    total += dg::match_detections(det, truth, 0.5).counts;
    ++images;
  }
  return total;
}
}  // namespace

TEST(detect_line_door_real, mcindoor_doors) {
  const fs::path dir = fs::path(DOORGEOM_SHARED_DATA_DIR) / "mcindoor-doors-dev";
  if (!fs::is_directory(dir)) GTEST_SKIP() << dir << " not found: real-photograph check skipped";
  dg::prf scores[2];
  int k = 0;
  for (const bool paper : {true, false}) {
    const char* name = paper ? "paper" : "improved";
    const auto p = paper ? dg::line_door_params::paper() : dg::line_door_params{};
    const auto fp =
        paper ? dg::line_door_frontend_params::paper() : dg::line_door_frontend_params{};
    std::size_t images = 0;
    const auto c = run(dir, p, fp, images);
    const auto s = c.scores();
    std::printf("mcindoor %s: %zu images, P %.3f R %.3f (TP %zu FP %zu FN %zu)\n", name, images,
                s.precision, s.recall, c.true_positives, c.false_positives, c.false_negatives);
    EXPECT_GT(images, 0u);
    scores[k++] = s;
  }
  // Measured (27 photos, 28 doors): paper (published LSD) P 0.462 R 0.214; improved P 1.000
  // R 0.786 (README; P 0.833 R 0.536 before this round's shape and frame rules, chained
  // verticals, the frontal border evidence, LSD without sub-sampling and Canny 25 / 75), R 0.821
  // with the length-scaled chain gap (chain_gap_per_length 0.25: 23 of 28). The bars
  // (P >= 0.90, R >= 0.80) are met; these floors guard what the improved preset reaches (0.80 is
  // one door under 0.821).
  EXPECT_GE(scores[1].precision, 0.90);
  EXPECT_GE(scores[1].recall, 0.80);
  EXPECT_GT(scores[1].recall, scores[0].recall);
}

}  // namespace test_detect_line_door_real_opencv
