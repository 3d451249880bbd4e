// SPDX-License-Identifier: BSD-3-Clause
// The door-leaf pipeline (door-leaf-detection-3d-sensor) per stage on a 640x480 organized
// structured-light cloud (about 300 000 points), side by side with PCL's VoxelGrid,
// NormalEstimation, RegionGrowing, ConvexHull and SACSegmentation when PCL is found.
#include <benchmark/benchmark.h>

#include <vector>

#include <doorgeom/cloud/convex_hull.hpp>
#include <doorgeom/cloud/neighbours.hpp>
#include <doorgeom/cloud/normals.hpp>
#include <doorgeom/cloud/ransac_plane.hpp>
#include <doorgeom/cloud/region_growing.hpp>
#include <doorgeom/cloud/voxel_grid.hpp>
#include <doorgeom/detect/door_leaf_detector.hpp>

#include "cloud_test_scene.hpp"

#ifdef DOORGEOM_HAVE_PCL
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

#include <doorgeom/adapters/pcl.hpp>
#endif

namespace {
using V3 = Eigen::Vector3f;

// Stage settings shared by both libraries (the paper preset's values).
constexpr float leaf = 0.02f, normal_radius = 0.05f;

struct fixture {
  doorgeom::point_cloud cloud;         // 640 x 480, the door 2.6 m ahead
  doorgeom::voxel_grid_result voxels;  // its voxel grid
  doorgeom::normals_result normals;
  doorgeom::grid_index index;
  doorgeom::neighbour_graph graph;
  std::vector<std::uint32_t> leaf_region;  // the largest vertical region (for hull and RANSAC)
  fixture() {
    doorgeom_test::door_scene s;
    s.distance = 2.6f;
    s.noise_scale = 0.5f;
    cloud = s.render();
    voxels = doorgeom::voxel_grid(cloud.view(), doorgeom::voxel_grid_params{leaf});
    index.build(voxels.view(), normal_radius);
    doorgeom::normals_scratch sc;
    doorgeom::estimate_normals(voxels.view(), index, doorgeom::normal_params{normal_radius},
                               normals, &graph, 0.03f, sc);
    doorgeom::region_growing_workspace ws;
    doorgeom::region_growing_result rg;
    doorgeom::region_growing(normals, graph, {}, ws, rg);
    for (std::size_t r = 0; r < rg.regions(); ++r) {
      const auto n = normals.normals[*rg.region_begin(r)];
      if (std::abs(n.y()) < 0.3f) {
        leaf_region.assign(rg.region_begin(r), rg.region_end(r));
        break;
      }
    }
  }
};
const fixture& fx() {
  static const fixture f;
  return f;
}

void count(benchmark::State& state, std::size_t n) {
  state.counters["points"] = static_cast<double>(n);
}

// --- doorgeom
// -------------------------------------------------------------------------------------
void bm_doorgeom_voxel_grid(benchmark::State& state) {
  const auto& f = fx();
  doorgeom::voxel_grid_workspace ws;
  doorgeom::voxel_grid_result out;
  for (auto _ : state) {
    doorgeom::voxel_grid(f.cloud.view(), {leaf}, ws, out);
    benchmark::DoNotOptimize(out.points.data());
  }
  state.counters["out"] = static_cast<double>(out.points.size());
  count(state, f.cloud.points.size());
}
void bm_doorgeom_normals(benchmark::State& state) {
  const auto& f = fx();
  doorgeom::grid_index idx;
  doorgeom::normals_result out;
  doorgeom::normals_scratch sc;
  for (auto _ : state) {
    idx.build(f.voxels.view(),
              normal_radius);  // the index is part of the stage (PCL: its k-d tree)
    doorgeom::estimate_normals(f.voxels.view(), idx, doorgeom::normal_params{normal_radius}, out,
                               nullptr, 0.0f, sc);
  }
  count(state, f.voxels.points.size());
}
void bm_doorgeom_region_growing(benchmark::State& state) {
  const auto& f = fx();
  doorgeom::region_growing_workspace ws;
  doorgeom::region_growing_result rg;
  doorgeom::neighbour_graph g;
  doorgeom::radius_graph_workspace gws;
  for (auto _ : state) {
    doorgeom::build_radius_graph(f.index, f.voxels.points.size(), 0.03f, g,
                                 gws);  // neighbours included
    doorgeom::region_growing(f.normals, g, {}, ws, rg);
    benchmark::DoNotOptimize(rg.regions());
  }
  state.counters["regions"] = static_cast<double>(rg.regions());
  count(state, f.voxels.points.size());
}
void bm_doorgeom_convex_hull(benchmark::State& state) {
  const auto& f = fx();
  const auto pl = doorgeom::plane3f::from_point_normal(V3(0, 0, 2.64f), V3(0, 0, -1));
  const auto frame = doorgeom::plane_frame::make(pl, V3(0, -1, 0), V3(0, 0, 2.64f));
  doorgeom::hull_workspace ws;
  std::vector<Eigen::Vector2f> hull;
  for (auto _ : state) {
    doorgeom::region_hull(f.voxels.view(), f.leaf_region.begin(), f.leaf_region.end(), frame, ws,
                          hull);
    benchmark::DoNotOptimize(hull.size());
  }
  count(state, f.leaf_region.size());
}
void bm_doorgeom_ransac_plane(benchmark::State& state) {
  const auto& f = fx();
  doorgeom::ransac_plane_workspace ws;
  doorgeom::ransac_plane_params p;
  doorgeom::ransac_plane_result plane;
  for (auto _ : state) {
    doorgeom::ransac_plane(f.voxels.view(), f.leaf_region.begin(), f.leaf_region.end(), p, ws,
                           plane);
    benchmark::DoNotOptimize(plane.found);
  }
  state.counters["iterations"] = static_cast<double>(plane.iterations);
  count(state, f.leaf_region.size());
}
void bm_doorgeom_pipeline(benchmark::State& state) {
  const auto& f = fx();
  doorgeom::door_leaf_workspace ws;
  const auto p = doorgeom::door_leaf_params::paper();
  doorgeom::door_leaf_result out;
  for (auto _ : state) {
    doorgeom::detect_door_leaves(f.cloud.view(), p, ws, out);
    benchmark::DoNotOptimize(out.doors.data());
  }
  state.counters["doors"] = static_cast<double>(out.doors.size());
  state.counters["confidence"] = out.doors.empty() ? 0.0 : out.doors[0].confidence;
  count(state, f.cloud.points.size());
}
BENCHMARK(bm_doorgeom_voxel_grid)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_doorgeom_normals)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_doorgeom_region_growing)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_doorgeom_convex_hull)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_doorgeom_ransac_plane)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_doorgeom_pipeline)->Unit(benchmark::kMillisecond);

#ifdef DOORGEOM_HAVE_PCL
// --- PCL 1.13
// ---------------------------------------------------------------------------------------
using PC = pcl::PointCloud<pcl::PointXYZ>;
struct pcl_fixture {
  PC::Ptr cloud, voxels, region;
  pcl::PointCloud<pcl::Normal>::Ptr normals;
  pcl_fixture() {
    cloud = PC::Ptr(new PC(doorgeom::to_pcl(fx().cloud.view())));
    voxels = PC::Ptr(new PC);
    for (const auto& p : fx().voxels.points) voxels->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    region = PC::Ptr(new PC);
    for (auto i : fx().leaf_region) region->push_back((*voxels)[i]);
    normals.reset(new pcl::PointCloud<pcl::Normal>);
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(voxels);
    ne.setSearchMethod(
        pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
    ne.setRadiusSearch(normal_radius);
    ne.compute(*normals);
  }
};
const pcl_fixture& pfx() {
  static const pcl_fixture f;
  return f;
}
void bm_pcl_voxel_grid(benchmark::State& state) {
  const auto& f = pfx();
  PC out;
  for (auto _ : state) {
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setInputCloud(f.cloud);
    vg.setLeafSize(leaf, leaf, leaf);
    vg.filter(out);
  }
  state.counters["out"] = static_cast<double>(out.size());
  count(state, f.cloud->size());
}
void bm_pcl_normal_estimation(benchmark::State& state) {
  const auto& f = pfx();
  pcl::PointCloud<pcl::Normal> out;
  for (auto _ : state) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;  // builds its k-d tree
    ne.setInputCloud(f.voxels);
    ne.setSearchMethod(
        pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
    ne.setRadiusSearch(normal_radius);
    ne.compute(out);
  }
  count(state, f.voxels->size());
}
void bm_pcl_region_growing(benchmark::State& state) {
  const auto& f = pfx();
  std::vector<pcl::PointIndices> clusters;
  for (auto _ : state) {
    pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> rg;
    rg.setInputCloud(f.voxels);
    rg.setInputNormals(f.normals);
    rg.setSearchMethod(
        pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
    rg.setNumberOfNeighbours(8);  // about the 3 cm neighbourhood of a 2 cm voxel grid
    rg.setMinClusterSize(50);
    rg.setSmoothnessThreshold(0.0873f);
    rg.setCurvatureThreshold(0.05f);
    rg.extract(clusters);
  }
  state.counters["regions"] = static_cast<double>(clusters.size());
  count(state, f.voxels->size());
}
void bm_pcl_convex_hull(benchmark::State& state) {
  const auto& f = pfx();
  PC flat;
  for (const auto& p : *f.region) flat.push_back(pcl::PointXYZ(p.x, p.y, 2.64f));  // projected
  PC::Ptr fp(new PC(flat));
  PC out;
  for (auto _ : state) {
    pcl::ConvexHull<pcl::PointXYZ> ch;
    ch.setInputCloud(fp);
    ch.setDimension(2);
    ch.reconstruct(out);
  }
  count(state, f.region->size());
}
void bm_pcl_sac_plane(benchmark::State& state) {
  const auto& f = pfx();
  pcl::PointIndices inl;
  pcl::ModelCoefficients coef;
  for (auto _ : state) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(0.01);
    seg.setInputCloud(f.region);
    seg.segment(inl, coef);
  }
  count(state, f.region->size());
}
BENCHMARK(bm_pcl_voxel_grid)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_pcl_normal_estimation)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_pcl_region_growing)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_pcl_convex_hull)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_pcl_sac_plane)->Unit(benchmark::kMillisecond);
#endif

}  // namespace
