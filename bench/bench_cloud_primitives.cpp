// SPDX-License-Identifier: BSD-3-Clause
// The door-leaf pipeline's remaining primitives on their own: neighbour queries, border raster
// and frame lines, Euclidean clustering, and the PCD reader on PCL's office1.pcd when present.
#include <benchmark/benchmark.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <doorgeom/cloud/boundary.hpp>
#include <doorgeom/cloud/euclidean_cluster.hpp>
#include <doorgeom/cloud/neighbours.hpp>
#include <doorgeom/cloud/voxel_grid.hpp>
#include <doorgeom/io/pcd_read.hpp>

#include "cloud_test_scene.hpp"

#ifndef DOORGEOM_BENCH_SHARED_DATA
#define DOORGEOM_BENCH_SHARED_DATA "../shared/data"  // relative to the project root
#endif

namespace {

const doorgeom::voxel_grid_result& voxels() {
  static const doorgeom::voxel_grid_result v = [] {
    doorgeom_test::door_scene s;
    s.distance = 2.6f;
    s.noise_scale = 0.5f;
    return doorgeom::voxel_grid(s.render().view(), doorgeom::voxel_grid_params{0.02f});
  }();
  return v;
}

void bm_grid_index_build(benchmark::State& state) {
  doorgeom::grid_index idx;
  for (auto _ : state) idx.build(voxels().view(), 0.05f);
  state.counters["points"] = static_cast<double>(voxels().points.size());
}
void bm_grid_radius_search(benchmark::State& state) {
  const doorgeom::grid_index idx(voxels().view(), 0.05f);
  std::vector<std::uint32_t> out;
  std::size_t q = 0, found = 0;
  for (auto _ : state) {
    found += idx.radius_search(voxels().points[q], 0.05f, out);
    q = (q + 7919) % voxels().points.size();
  }
  state.counters["mean_found"] =
      static_cast<double>(found) / static_cast<double>(state.iterations());
}
void bm_grid_knn_search(benchmark::State& state) {
  const doorgeom::grid_index idx(voxels().view(), 0.05f);
  std::vector<std::uint32_t> out;
  std::vector<float> d2;
  std::size_t q = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        idx.knn_search(voxels().points[q], static_cast<std::size_t>(state.range(0)), out, d2));
    q = (q + 7919) % voxels().points.size();
  }
}
// A 0.86 x 2 m leaf at 3 mm spacing with a handle hole (about 190 000 points).
std::vector<Eigen::Vector2f> leaf_points() {
  std::vector<Eigen::Vector2f> pts;
  for (int i = 0; i <= 286; ++i)
    for (int j = 0; j <= 666; ++j) {
      const Eigen::Vector2f p(0.003f * i, 0.003f * j);
      if (p.x() > 0.68f && p.x() < 0.8f && p.y() > 1.02f && p.y() < 1.08f) continue;
      pts.push_back(p);
    }
  return pts;
}
void bm_find_borders(benchmark::State& state) {
  const auto pts = leaf_points();
  doorgeom::boundary_workspace ws;
  doorgeom::boundary_result borders;
  for (auto _ : state) {
    doorgeom::find_borders(pts, {}, ws, borders);
    benchmark::DoNotOptimize(borders.outer.size());
  }
  state.counters["points"] = static_cast<double>(pts.size());
  state.counters["inner"] = static_cast<double>(borders.inner.size());
}
void bm_fit_vertical_lines(benchmark::State& state) {
  const auto pts = leaf_points();
  const auto outer = doorgeom::find_borders(pts).outer;
  doorgeom::vertical_lines_workspace ws;
  doorgeom::vertical_lines_result lines;
  for (auto _ : state) {
    doorgeom::fit_vertical_lines(pts, outer, {}, ws, lines);
    benchmark::DoNotOptimize(lines.found);
  }
  state.counters["border_points"] = static_cast<double>(outer.size());
}
void bm_euclidean_cluster(benchmark::State& state) {
  doorgeom::euclidean_cluster_workspace ws;
  doorgeom::euclidean_cluster_result clusters;
  for (auto _ : state) {
    doorgeom::euclidean_cluster(voxels().view(), {0.03f, 1}, ws, clusters);
    benchmark::DoNotOptimize(clusters.clusters());
  }
  state.counters["clusters"] = static_cast<double>(clusters.clusters());
}
void bm_read_pcd_office1(benchmark::State& state) {
  const std::string path = std::string(DOORGEOM_BENCH_SHARED_DATA) + "/pcl-office1/office1.pcd";
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    state.SkipWithError("office1.pcd absent");
    return;
  }
  const std::vector<char> buf((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
  for (auto _ : state)
    benchmark::DoNotOptimize(doorgeom::parse_pcd(buf.data(), buf.size()).points.data());
  state.counters["bytes"] = static_cast<double>(buf.size());
}
BENCHMARK(bm_grid_index_build)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_grid_radius_search);
BENCHMARK(bm_grid_knn_search)->Arg(8)->Arg(30);
BENCHMARK(bm_find_borders)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_fit_vertical_lines)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_euclidean_cluster)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_read_pcd_office1)->Unit(benchmark::kMillisecond);

}  // namespace
