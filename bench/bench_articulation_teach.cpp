// SPDX-License-Identifier: BSD-3-Clause
// Doors and drawers taught by demonstration (teaching-doors-drawers-ddd) per stage on a 16-frame
// 640x480 structured-light `demonstration` sequence (doorgeom-synth, seed 1, sequence 1: a
// kitchen-cabinet door), and DDD-SE on one of its frames; fit_articulation on a 300-point arc.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <doorgeom/articulation/fit.hpp>
#include <doorgeom/articulation/state.hpp>
#include <doorgeom/articulation/teach.hpp>
#include <doorgeom/synth.hpp>

namespace {

struct fixture {
  doorgeom::pinhole_camerad camera;
  std::vector<doorgeom::image<float>> depth;
  std::vector<doorgeom::depth_frame> frames;
  doorgeom::teach_result taught;
  doorgeom::moving_parts_result mphs;
  doorgeom::integrate_result hyps;
  fixture() {
    namespace ds = doorgeom::synth;
    doorgeom::synth::render_options o;
    o.images = o.labels = o.segments = false;
    for (const ds::shot& sh : ds::sequences::demonstration(1, 1)) {
      ds::frame f = ds::render(sh, o);
      camera = f.depth_camera;
      depth.push_back(std::move(f.depth));
    }
    for (const auto& d : depth) frames.push_back({d.view(), {}});
    taught = doorgeom::teach_from_demonstration(frames, camera);
    mphs = doorgeom::extract_moving_parts(frames, camera);
    hyps = doorgeom::integrate_hypotheses(mphs.hypotheses);
  }
};

const fixture& data() {
  static const fixture f;
  return f;
}

void BM_articulation_planar_patches(benchmark::State& state) {
  const fixture& f = data();
  doorgeom::planar_patches_workspace ws;
  doorgeom::planar_patches_result out;
  for (auto _ : state) {
    doorgeom::planar_patches(f.frames[8], f.camera, {}, ws, out);
    benchmark::DoNotOptimize(out.offsets.data());
  }
  state.counters["patches"] = double(out.patches());
}
BENCHMARK(BM_articulation_planar_patches)->Unit(benchmark::kMillisecond);

void BM_articulation_moving_parts(benchmark::State& state) {
  const fixture& f = data();
  doorgeom::moving_part_workspace ws;
  doorgeom::moving_parts_result out;
  for (auto _ : state) {
    doorgeom::extract_moving_parts(f.frames, f.camera, {}, ws, out);
    benchmark::DoNotOptimize(out.hypotheses.data());
  }
  state.counters["mphs"] = double(out.hypotheses.size());
}
BENCHMARK(BM_articulation_moving_parts)->Unit(benchmark::kMillisecond);

void BM_articulation_integrate(benchmark::State& state) {
  const fixture& f = data();
  doorgeom::integrate_result out;
  for (auto _ : state) {
    doorgeom::integrate_hypotheses(f.mphs.hypotheses, {}, out);
    benchmark::DoNotOptimize(out.hypotheses.data());
  }
  state.counters["hypotheses"] = double(out.hypotheses.size());
}
BENCHMARK(BM_articulation_integrate)->Unit(benchmark::kMillisecond);

void BM_articulation_evaluate_hypotheses(benchmark::State& state) {
  const fixture& f = data();
  doorgeom::sequence_cost_workspace ws;
  doorgeom::sequence_cost out;
  const doorgeom::hypothesis_cost_params p;
  for (auto _ : state)
    for (const auto& H : f.hyps.hypotheses) {
      doorgeom::evaluate_sequence(H, f.frames, f.camera, p, ws, out);
      benchmark::DoNotOptimize(out.best.cost);
    }
  state.counters["hypotheses"] = double(f.hyps.hypotheses.size());
}
BENCHMARK(BM_articulation_evaluate_hypotheses)->Unit(benchmark::kMillisecond);

template <bool Paper>
void BM_articulation_teach(benchmark::State& state) {
  const fixture& f = data();
  doorgeom::teach_workspace ws;
  doorgeom::teach_result out;
  const doorgeom::teach_params p =
      Paper ? doorgeom::teach_params::paper() : doorgeom::teach_params{};
  for (auto _ : state) {
    doorgeom::teach_from_demonstration(f.frames, f.camera, p, ws, out);
    benchmark::DoNotOptimize(out.cost);
  }
  state.counters["found"] = out.found ? 1 : 0;
  state.counters["hypotheses"] = double(out.hypotheses);
}
BENCHMARK(BM_articulation_teach<false>)
    ->Name("BM_articulation_teach/improved")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_articulation_teach<true>)
    ->Name("BM_articulation_teach/paper")
    ->Unit(benchmark::kMillisecond);

void BM_articulation_estimate_state(benchmark::State& state) {
  const fixture& f = data();
  doorgeom::state_workspace ws;
  doorgeom::state_result out;
  const doorgeom::state_params p;
  for (auto _ : state) {
    doorgeom::estimate_state(f.taught.model, f.frames[10], f.camera, p, ws, out);
    benchmark::DoNotOptimize(out.state);
  }
  state.counters["found"] = out.found ? 1 : 0;
}
BENCHMARK(BM_articulation_estimate_state)->Unit(benchmark::kMillisecond);

void BM_articulation_fit(benchmark::State& state) {
  std::vector<Eigen::Vector3d> q;
  for (int i = 0; i < 300; ++i) {
    const double a = 1.4 * i / 299.0;
    q.emplace_back(0.35 * std::cos(a), 0.001 * std::sin(37.0 * i), 0.35 * std::sin(a));
  }
  for (auto _ : state) {
    const auto r = doorgeom::fit_articulation(q);
    benchmark::DoNotOptimize(r.best.radius_m);
  }
}
BENCHMARK(BM_articulation_fit)->Unit(benchmark::kMicrosecond);

}  // namespace
