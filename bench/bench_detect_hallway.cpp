// SPDX-License-Identifier: BSD-3-Clause
// The hallway doorway detector end to end on a 12-frame sweep of 640x480 colour + 164x120 depth
// (tests/support/hallway_sweep_fixture.hpp: textured wall, markers, a recessed coloured door,
// frames 245 px apart as in doorgeom-synth's hallway_sweep), the recommended preset and paper().
// Args: preset (0 recommended, 1 paper).
#include <benchmark/benchmark.h>

#include <doorgeom/detect/hallway_doorway_detector.hpp>

#include "hallway_sweep_fixture.hpp"

namespace {

using namespace doorgeom;

void bm_detect_hallway_sweep(benchmark::State& state) {
  test::hallway_fixture f;
  f.width = 640;
  f.height = 480;
  f.frames = 12;
  f.step_px = 245;
  f.door_x0 = 1400;
  f.door_x1 = 2100;
  f.build();
  const hallway_sweep s = f.sweep();
  const hallway_doorway_params p =
      state.range(0) == 0 ? hallway_doorway_params{} : hallway_doorway_params::paper();
  hallway_doorway_workspace ws;
  hallway_doorway_result out;
  detect_hallway_doorways(s, p, ws, out);
  for (auto _ : state) {
    detect_hallway_doorways(s, p, ws, out);
    benchmark::DoNotOptimize(out.doorways.data());
  }
  state.counters["doorways"] = static_cast<double>(out.doorways.size());
  state.counters["frames"] = 12;
}
BENCHMARK(bm_detect_hallway_sweep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
