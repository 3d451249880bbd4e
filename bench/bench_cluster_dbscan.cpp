// SPDX-License-Identifier: BSD-3-Clause
// Point DBSCAN with the grid index, 2-D and 3-D, n = 1 000 .. 100 000 points of Gaussian blobs
// and clutter at constant density, eps 0.5, min_pts 5 (scikit-learn's defaults).
// bench/peers/sklearn_point_dbscan.py runs the same inputs through scikit-learn's DBSCAN.
#include <benchmark/benchmark.h>

#include <doorgeom/cluster/dbscan.hpp>

#include "fragmented_lines.hpp"
#include "peer_dump_util.hpp"

namespace {
template <int D>
void bm_point_dbscan(benchmark::State& state) {
  const auto pts = doorgeom_test::blob_points<D>(std::size_t(state.range(0)), 1);
  const doorgeom::dbscan_params params{0.5, 5};
  doorgeom::point_dbscan_workspace<double, D> ws;
  doorgeom::dbscan_result r;
  doorgeom::dbscan_points(pts, params, ws, r);
  if (std::FILE* f = doorgeom_bench::open_peer_file("points" + std::to_string(D) + "d_" +
                                                    std::to_string(pts.size()) + ".txt")) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      for (int d = 0; d < D; ++d) std::fprintf(f, "%.17g ", pts[i][d]);
      std::fprintf(f, "%d\n", r.labels[i]);
    }
    std::fclose(f);
  }
  for (auto _ : state) {
    doorgeom::dbscan_points(pts, params, ws, r);
    benchmark::DoNotOptimize(r.labels.data());
  }
  state.counters["clusters"] = double(r.cluster_count);
  state.SetComplexityN(state.range(0));
}
void bm_point_dbscan_2d(benchmark::State& s) {
  bm_point_dbscan<2>(s);
}
void bm_point_dbscan_3d(benchmark::State& s) {
  bm_point_dbscan<3>(s);
}
}  // namespace

BENCHMARK(bm_point_dbscan_2d)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_point_dbscan_3d)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
