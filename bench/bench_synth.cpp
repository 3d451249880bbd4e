// SPDX-License-Identifier: BSD-3-Clause
// Synthetic frames per second for each preset at its native size (full render: images, depth
// through the preset's sensor, organized cloud, labels, ground truth incl. visible segments),
// plus the parts of a frame on their own. Scene building is outside the timed loop.
#include <benchmark/benchmark.h>

#include <string>

#include <doorgeom/synth.hpp>

namespace ds = doorgeom::synth;

namespace {

// 0-5: the presets at their first native size (even indices); 6, 7: the second native size of
// corridor_lines (640x320) and open_doors_rgbd (400x600) (odd indices)
const char* const preset_names[] = {"corridor_lines", "open_doors_rgbd", "door_leaf_3d",
                                    "hallway_sweep",  "demonstration",   "approach",
                                    "corridor_lines", "open_doors_rgbd"};

void bm_synth_frame(benchmark::State& state, const ds::render_options& opt) {
  const std::string name = preset_names[state.range(0)];
  // a few different frames of the preset, rendered in turn
  std::vector<ds::shot> shots;
  const std::size_t odd = state.range(0) >= 6 ? 1 : 0;
  for (std::size_t i = 0; i < 4; ++i) shots.push_back(ds::presets::make(name, 1, 2 * i + odd));
  std::size_t k = 0, segments = 0, boxes = 0;
  for (auto _ : state) {
    const ds::shot& sh = shots[k++ % shots.size()];
    ds::frame f = ds::render(sh, opt);
    segments += f.truth.segments.size();
    boxes += sh.world.boxes.size();
    benchmark::DoNotOptimize(f.gray.data());
  }
  state.SetLabel(name + " " + std::to_string(shots[0].camera.width) + "x" +
                 std::to_string(shots[0].camera.height));
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["boxes"] = static_cast<double>(boxes) / static_cast<double>(state.iterations());
  state.counters["segments"] =
      static_cast<double>(segments) / static_cast<double>(state.iterations());
}

void bm_synth_full(benchmark::State& state) {
  bm_synth_frame(state, {});
}

void bm_synth_depth_only(benchmark::State& state) {
  ds::render_options opt;
  opt.images = false;
  opt.segments = false;
  bm_synth_frame(state, opt);
}

void bm_synth_scene_build(benchmark::State& state) {
  const std::string name = preset_names[state.range(0)];
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ds::presets::make(name, 1, i++).world.boxes.size());
  state.SetLabel(name);
}

}  // namespace

BENCHMARK(bm_synth_full)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_synth_depth_only)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_synth_scene_build)->DenseRange(0, 5)->Unit(benchmark::kMicrosecond);
