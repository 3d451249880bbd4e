// SPDX-License-Identifier: BSD-3-Clause
// Segment DBSCAN (thesis §4.2.4) with the modified distance: the exact bounding-box index against
// the O(n^2) brute force, n = 100 .. 20 000 segments of tiled synthetic fragment scenes (constant
// density: 600 x 400 px tiles of ~140 fragments). bench/peers/sklearn_segment_dbscan.py runs the
// same inputs through scikit-learn's DBSCAN(metric="precomputed").
#include <benchmark/benchmark.h>

#include <doorgeom/segments/dbscan.hpp>

#include "fragmented_lines.hpp"
#include "peer_dump_util.hpp"

namespace {
template <class Distance>
void dump(const std::vector<doorgeom::segment2d>& segs, const doorgeom::dbscan_result& r,
          const char* name) {
  if (std::FILE* f = doorgeom_bench::open_peer_file(std::string("segments_") + name + "_" +
                                                    std::to_string(segs.size()) + ".txt")) {
    for (std::size_t i = 0; i < segs.size(); ++i)
      std::fprintf(f, "%.17g %.17g %.17g %.17g %d\n", segs[i].a.x(), segs[i].a.y(), segs[i].b.x(),
                   segs[i].b.y(), r.labels[i]);
    std::fclose(f);
  }
}

template <class Distance>
void bm_segment_dbscan_indexed(benchmark::State& state, const char* name) {
  const auto segs = doorgeom_test::tiled_fragment_scenes(std::size_t(state.range(0)), 1);
  const doorgeom::segment_dbscan_params params;  // eps 6 px, min_pts 2
  doorgeom::segment_dbscan_workspace<double, Distance> ws;
  doorgeom::dbscan_result r;
  doorgeom::segment_dbscan(segs, params, Distance{}, ws, r);
  dump<Distance>(segs, r, name);
  for (auto _ : state) {
    doorgeom::segment_dbscan(segs, params, Distance{}, ws, r);
    benchmark::DoNotOptimize(r.labels.data());
  }
  state.counters["clusters"] = double(r.cluster_count);
  state.counters["index_entries"] = double(ws.index.entry_count());
  state.SetComplexityN(state.range(0));
}

template <class Distance>
void bm_segment_dbscan_brute_force(benchmark::State& state) {
  const auto segs = doorgeom_test::tiled_fragment_scenes(std::size_t(state.range(0)), 1);
  const doorgeom::segment_dbscan_params params;
  doorgeom::dbscan_result r;
  for (auto _ : state) {
    r = doorgeom::segment_dbscan_brute_force(segs, params, Distance{});
    benchmark::DoNotOptimize(r.labels.data());
  }
  state.counters["clusters"] = double(r.cluster_count);
  state.SetComplexityN(state.range(0));
}

void bm_segment_dbscan_modified_indexed(benchmark::State& s) {
  bm_segment_dbscan_indexed<doorgeom::modified_segment_distance>(s, "modified");
}
void bm_segment_dbscan_standard_indexed(benchmark::State& s) {
  bm_segment_dbscan_indexed<doorgeom::standard_segment_distance>(s, "standard");
}
void bm_segment_dbscan_modified_brute_force(benchmark::State& s) {
  bm_segment_dbscan_brute_force<doorgeom::modified_segment_distance>(s);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (const int n : {100, 300, 1000, 3000, 10000, 20000}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}
}  // namespace

BENCHMARK(bm_segment_dbscan_modified_indexed)->Apply(sizes)->Complexity();
BENCHMARK(bm_segment_dbscan_standard_indexed)->Apply(sizes)->Complexity();
BENCHMARK(bm_segment_dbscan_modified_brute_force)->Apply(sizes)->Complexity();
