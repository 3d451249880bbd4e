// SPDX-License-Identifier: BSD-3-Clause
// The detectors keep no global state: several threads, each with its own workspace, run the
// line-door detector and the door-leaf detector on synthetic frames at the same time and get
// exactly the single-threaded results. Run under ThreadSanitizer by scripts/ci-tsan (a data race
// between the threads is reported there); in a normal build it checks the determinism.
#include <gtest/gtest.h>

#include <cstddef>
#include <thread>
#include <vector>

#include <doorgeom/detect/door_leaf_detector.hpp>
#include <doorgeom/detect/line_door_detector.hpp>
#include <doorgeom/synth.hpp>
#include <doorgeom/synth/corridor_views.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_concurrency {

namespace dg = doorgeom;

namespace {
std::vector<std::vector<float>> door_corners(const dg::line_door_result<float>& r) {
  std::vector<std::vector<float>> out;
  for (const auto& d : r.doors) {
    std::vector<float> c;
    for (const auto& p : d.corners) c.insert(c.end(), {p.x(), p.y()});
    c.push_back(static_cast<float>(d.score));
    out.push_back(c);
  }
  return out;
}
std::vector<double> leaf_summary(const dg::door_leaf_result& r) {
  std::vector<double> s{double(r.doors.size()), double(r.candidates.size())};
  for (const auto& d : r.candidates) s.insert(s.end(), {d.confidence, d.width, d.height});
  return s;
}
}  // namespace

TEST(concurrency, detectors_on_separate_workspaces_agree_with_one_thread) {
  constexpr int frames = 4, threads = 4;
  dg::synth::render_options ro;
  std::vector<dg::image<std::uint8_t>> grays;
  std::vector<dg::point_cloud> clouds;
  for (int k = 0; k < frames; ++k) {
    grays.push_back(dg::synth::render(dg::synth::presets::corridor_door_views(1, k), ro).gray);
    dg::synth::render_options cloud_only;
    cloud_only.images = false;
    clouds.push_back(
        dg::synth::render(dg::synth::presets::door_leaf_3d(1, static_cast<std::size_t>(4 + 7 * k)),
                          cloud_only)
            .cloud);
  }
  // Reference: one thread, one workspace per detector.
  std::vector<std::vector<std::vector<float>>> lines_ref(frames);
  std::vector<std::vector<double>> leaf_ref(frames);
  {
    dg::line_door_detector_workspace lws;
    dg::door_leaf_workspace dws;
    dg::door_leaf_result leaves;
    dg::line_door_result<float> out;
    for (int k = 0; k < frames; ++k) {
      dg::detect_line_doors(dg::image_view<const std::uint8_t>(grays[k].view()),
                            dg::line_door_params{}, dg::line_door_frontend_params{}, lws, out);
      lines_ref[k] = door_corners(out);
      dg::detect_door_leaves(clouds[k].view(), dg::door_leaf_params{}, dws, leaves);
      leaf_ref[k] = leaf_summary(leaves);
    }
  }
  std::vector<int> mismatches(threads, 0);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      dg::line_door_detector_workspace lws;
      dg::door_leaf_workspace dws;
      dg::door_leaf_result leaves;
      dg::line_door_result<float> out;
      for (int rep = 0; rep < 2; ++rep)
        for (int i = 0; i < frames; ++i) {
          const int k = (i + t) % frames;  // the threads work on different frames at a time
          dg::detect_line_doors(dg::image_view<const std::uint8_t>(grays[k].view()),
                                dg::line_door_params{}, dg::line_door_frontend_params{}, lws, out);
          mismatches[t] += door_corners(out) != lines_ref[k];
          dg::detect_door_leaves(clouds[k].view(), dg::door_leaf_params{}, dws, leaves);
          mismatches[t] += leaf_summary(leaves) != leaf_ref[k];
        }
    });
  for (auto& th : pool) th.join();
  for (int t = 0; t < threads; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

}  // namespace test_concurrency
