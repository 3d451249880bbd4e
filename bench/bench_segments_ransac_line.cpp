// SPDX-License-Identifier: BSD-3-Clause
// RANSAC line prototypes (thesis §4.2.5): one cluster of 12 noisy fragments along a 300 px line
// plus 3 strays (~330 interpolated points at 1 px), horizontal and vertical; and every cluster of
// a synthetic scene after segment DBSCAN. bench/peers/sklearn_ransac.py fits the horizontal
// cluster's points with scikit-learn's RANSACRegressor.
#include <benchmark/benchmark.h>

#include <cmath>

#include <doorgeom/segments/dbscan.hpp>
#include <doorgeom/segments/ransac_line.hpp>

#include "fragmented_lines.hpp"
#include "peer_dump_util.hpp"

namespace {
using doorgeom::segment2d;
using doorgeom::vec2;

using doorgeom_test::ransac_cluster_at;

void bm_ransac_prototype_cluster(benchmark::State& state) {
  const double deg = double(state.range(0));
  const auto segs = ransac_cluster_at(deg, 1);
  std::vector<std::size_t> members(segs.size());
  for (std::size_t i = 0; i < members.size(); ++i) members[i] = i;
  doorgeom::line_prototype_params params;
  doorgeom::line_prototype_workspace<double> ws;
  auto p = doorgeom::fit_line_prototype(segs, members, params, ws);
  if (std::FILE* f = doorgeom_bench::open_peer_file("ransac_points_" +
                                                    std::to_string(state.range(0)) + ".txt")) {
    for (const auto& q : ws.points) std::fprintf(f, "%.17g %.17g\n", q.x(), q.y());
    std::fclose(f);
  }
  for (auto _ : state) {
    p = doorgeom::fit_line_prototype(segs, members, params, ws);
    benchmark::DoNotOptimize(p);
  }
  if (p) {
    state.counters["points"] = double(p->point_count);
    state.counters["inliers"] = double(p->inlier_count);
    state.counters["iterations"] = double(p->iterations);
    state.counters["angle_err_deg"] =
        std::acos(std::min(1.0, std::abs(p->fitted.direction.dot(vec2<double>(
                                    std::cos(deg * doorgeom::constants<double>::deg_to_rad()),
                                    std::sin(deg * doorgeom::constants<double>::deg_to_rad())))))) *
        doorgeom::constants<double>::rad_to_deg();
  }
}

void bm_ransac_prototypes_scene(benchmark::State& state) {
  const auto sc = doorgeom_test::make_fragment_scene(4100);
  const auto labels = doorgeom::segment_dbscan(sc.segments).labels;
  doorgeom::line_prototype_params params;
  doorgeom::line_prototype_workspace<double> ws;
  std::vector<doorgeom::line_prototype<double>> protos;
  for (auto _ : state) {
    doorgeom::line_prototypes(sc.segments, labels, params, ws, protos);
    benchmark::DoNotOptimize(protos.data());
  }
  state.counters["prototypes"] = double(protos.size());
  state.counters["segments"] = double(sc.segments.size());
}
}  // namespace

BENCHMARK(bm_ransac_prototype_cluster)->Arg(0)->Arg(90)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_ransac_prototypes_scene)->Unit(benchmark::kMicrosecond);
