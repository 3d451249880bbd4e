// SPDX-License-Identifier: BSD-3-Clause
// Benchmarks of the core geometry: segment distances, line and segment intersections, quad IoU
// (convex and bow-tie corner orders), convex hull, exact union area, plane fit, and depth image to
// organized cloud at 640x480. With OpenCV (DOORGEOM_HAVE_OPENCV) the IoU built on
// cv::intersectConvexConvex runs side by side on the same quads; its `max_abs_diff` counter is the
// largest IoU difference to doorgeom's.
//
// Inputs are generated once per benchmark, outside the timed loop, from fixed seeds. Each loop
// iteration processes a batch of `kBatch` items; items_per_second is the figure to compare.
#include <benchmark/benchmark.h>

#include <doorgeom/doorgeom.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#ifdef DOORGEOM_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace {

constexpr std::size_t kBatch = 1024;

// benchmark::DoNotOptimize through its const-reference overload. Google Benchmark 1.7.1 (Debian
// 12) with GCC miscompiles the non-const overload ("+m,r" asm operand) for doubles: a value passed
// through it came back as garbage (seen here as a nonsense rms counter at -O3 -DNDEBUG).
template <class T>
inline void keep(const T& value) {
  benchmark::DoNotOptimize(value);
}
constexpr double kTwoPi = 6.283185307179586;

template <class S>
std::vector<doorgeom::segment<S>> random_segments(std::size_t n, std::uint64_t seed) {
  doorgeom::random_engine rng(seed);
  std::vector<doorgeom::segment<S>> out;
  for (std::size_t i = 0; i < n; ++i) {
    // One draw a statement: the order of a call's argument evaluations is the compiler's.
    const S x0 = rng.uniform(S(0), S(640)), y0 = rng.uniform(S(0), S(480));
    const S x1 = rng.uniform(S(0), S(640)), y1 = rng.uniform(S(0), S(480));
    out.emplace_back(x0, y0, x1, y1);
  }
  return out;
}

// Door-like quads: a random convex quad on an ellipse and a second one overlapping it (as in
// tests/peers/peer_dump.cpp), corners counter-clockwise.
template <class S>
doorgeom::quad<S> quad_on_ellipse(doorgeom::random_engine& rng, double cx, double cy, double rx,
                                  double ry, double rot) {
  double ang[4];
  for (double& a : ang) a = rng.uniform(0.0, kTwoPi);
  std::sort(ang, ang + 4);
  doorgeom::quad<S> q;
  for (std::size_t i = 0; i < 4; ++i) {
    const double x = rx * std::cos(ang[i]), y = ry * std::sin(ang[i]);
    q[i] = doorgeom::vec2<S>(S(cx + x * std::cos(rot) - y * std::sin(rot)),
                             S(cy + x * std::sin(rot) + y * std::cos(rot)));
  }
  return q;
}

template <class S>
struct quad_pairs {
  std::vector<doorgeom::quad<S>> a, b;
};

template <class S>
quad_pairs<S> random_quad_pairs(std::size_t n, bool bow_tie, std::uint64_t seed) {
  doorgeom::random_engine rng(seed);
  quad_pairs<S> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double cx = rng.uniform(100.0, 500.0), cy = rng.uniform(100.0, 400.0);
    const double rx = rng.uniform(20.0, 100.0), ry = rng.uniform(40.0, 200.0);
    auto a = quad_on_ellipse<S>(rng, cx, cy, rx, ry, rng.uniform(-0.2, 0.2));
    const double r = 0.5 * std::min(rx, ry);
    const double bx = cx + rng.uniform(-r, r), by = cy + rng.uniform(-r, r);
    const double brx = rng.uniform(0.5, 1.5) * rx, bry = rng.uniform(0.5, 1.5) * ry;
    auto b = quad_on_ellipse<S>(rng, bx, by, brx, bry, rng.uniform(-0.2, 0.2));
    if (bow_tie) {  // corners 0 1 3 2: the diagonals become edges
      std::swap(a[2], a[3]);
      std::swap(b[1], b[2]);
    }
    out.a.push_back(a);
    out.b.push_back(b);
  }
  return out;
}

template <class S>
doorgeom::polygon<S> as_polygon(const doorgeom::quad<S>& q) {
  return doorgeom::polygon<S>(q.begin(), q.end());
}

// --- segments and lines --------------------------------------------------------------------------

template <class S>
void bm_segment_point_distances(benchmark::State& state) {
  const auto segs = random_segments<S>(kBatch, 1);
  const auto pts = random_segments<S>(kBatch, 2);
  for (auto _ : state) {
    S acc = 0;
    for (std::size_t i = 0; i < kBatch; ++i)
      acc += doorgeom::distance_to_segment(pts[i].a, segs[i]) +
             doorgeom::distance_to_line(pts[i].b, segs[i]);
    keep(acc);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kBatch));
}

template <class S>
void bm_segment_pair_measures(benchmark::State& state) {
  // The pairwise measures of segment clustering: min endpoint distance, angle, signed overlap.
  const auto s = random_segments<S>(kBatch, 3);
  const auto t = random_segments<S>(kBatch, 4);
  for (auto _ : state) {
    S acc = 0;
    for (std::size_t i = 0; i < kBatch; ++i) {
      acc += doorgeom::min_endpoint_distance(s[i], t[i]) + doorgeom::angle_between(s[i], t[i]);
      acc += doorgeom::overlap_along(s[i], t[i], doorgeom::direction(s[i]));
    }
    keep(acc);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kBatch));
}

// Intersects s[i] with t[i] through `meet` (returns an optional point) over one batch per
// iteration; counts the hit rate.
template <class S, class Meet>
void run_intersections(benchmark::State& state, Meet meet) {
  const auto s = random_segments<S>(kBatch, 5);
  const auto t = random_segments<S>(kBatch, 6);
  std::size_t found = 0;
  for (auto _ : state) {
    S acc = 0;
    for (std::size_t i = 0; i < kBatch; ++i)
      if (auto p = meet(s[i], t[i])) {
        acc += p->x();
        ++found;
      }
    keep(acc);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kBatch));
  state.counters["hit_rate"] = double(found) / double(state.iterations() * kBatch);
}

template <class S>
void bm_line_intersection(benchmark::State& state) {
  run_intersections<S>(state, [](const doorgeom::segment<S>& a, const doorgeom::segment<S>& b) {
    return doorgeom::intersect(doorgeom::line<S>::through(a), doorgeom::line<S>::through(b));
  });
}

template <class S>
void bm_segment_intersection(benchmark::State& state) {
  run_intersections<S>(state, [](const doorgeom::segment<S>& a, const doorgeom::segment<S>& b) {
    return doorgeom::intersect(a, b);
  });
}

template <class S>
void bm_extend_to_line(benchmark::State& state) {
  const auto s = random_segments<S>(kBatch, 7);
  const auto t = random_segments<S>(kBatch, 8);
  for (auto _ : state) {
    S acc = 0;
    for (std::size_t i = 0; i < kBatch; ++i)
      if (auto e = doorgeom::extend_to(s[i], doorgeom::line<S>::through(t[i]))) acc += e->a.x();
    keep(acc);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kBatch));
}

// --- polygons ------------------------------------------------------------------------------------

template <class S>
void bm_quad_iou(benchmark::State& state) {
  const bool bow_tie = state.range(0) != 0;
  const auto q = random_quad_pairs<S>(kBatch, bow_tie, 9);
  double mean = 0;
  for (auto _ : state) {
    S acc = 0;
    for (std::size_t i = 0; i < kBatch; ++i) acc += doorgeom::iou(q.a[i], q.b[i]);
    keep(acc);
    mean = double(acc) / kBatch;
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kBatch));
  state.counters["mean_iou"] = mean;
  state.SetLabel(bow_tie ? "bow-tie corners" : "convex corners");
}

template <class S>
void bm_polygon_iou(benchmark::State& state) {
  // The std::vector overload (allocates its clipping scratch), on the same convex quads.
  const auto q = random_quad_pairs<S>(kBatch, false, 9);
  std::vector<doorgeom::polygon<S>> a, b;
  for (std::size_t i = 0; i < kBatch; ++i) {
    a.push_back(as_polygon(q.a[i]));
    b.push_back(as_polygon(q.b[i]));
  }
  for (auto _ : state) {
    S acc = 0;
    for (std::size_t i = 0; i < kBatch; ++i) acc += doorgeom::iou(a[i], b[i]);
    keep(acc);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kBatch));
}

template <class S>
void bm_convex_hull(benchmark::State& state) {
  const auto n = std::size_t(state.range(0));
  doorgeom::random_engine rng(10);
  doorgeom::polygon<S> pts;
  for (std::size_t i = 0; i < n; ++i) {
    const S x = rng.normal(S(0), S(1)), y = rng.normal(S(0), S(1));
    pts.emplace_back(x, y);
  }
  std::size_t hull = 0;
  for (auto _ : state) {
    const auto h = doorgeom::convex_hull(pts);
    hull = h.size();
    keep(h.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
  state.counters["hull_vertices"] = double(hull);
}

template <class S>
void bm_union_area(benchmark::State& state) {
  // N overlapping door quads in one image (the thesis' area metrics take unions of a few).
  const auto n = std::size_t(state.range(0));
  const auto q = random_quad_pairs<S>(n / 2, false, 11);
  std::vector<doorgeom::polygon<S>> polys;
  for (std::size_t i = 0; i < n / 2; ++i) {
    polys.push_back(as_polygon(q.a[i]));
    polys.push_back(as_polygon(q.b[i]));
  }
  S area = 0;
  for (auto _ : state) {
    area = doorgeom::union_area(polys);
    keep(area);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()));
  state.counters["polygons"] = double(n);
}

// --- 3-D -----------------------------------------------------------------------------------------

template <class S>
void bm_fit_plane(benchmark::State& state) {
  const auto n = std::size_t(state.range(0));
  doorgeom::random_engine rng(12);
  std::vector<doorgeom::vec3<S>> pts;
  for (std::size_t i = 0; i < n; ++i) {
    const S x = rng.uniform(S(-1), S(1)), y = rng.uniform(S(-1), S(1));
    pts.emplace_back(x, y, S(2) + rng.normal(S(0), S(0.01)));
  }
  double rms = 0;
  for (auto _ : state) {
    const auto f = doorgeom::fit_plane<S>(pts.begin(), pts.end());
    rms = f ? double(f->rms) : -1;
    keep(rms);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
  state.counters["rms"] = rms;
}

template <class T>
void bm_depth_to_cloud(benchmark::State& state) {
  // 640x480 depth image (float metres or uint16 millimetres) into a reused organized cloud.
  const int w = 640, h = 480;
  const doorgeom::pinhole_camera<float> cam;
  std::vector<T> depth(std::size_t(w * h));
  doorgeom::random_engine rng(13);
  for (auto& d : depth)
    d = std::is_floating_point<T>::value ? T(rng.uniform(0.5, 5.0)) : T(rng.uniform_int(500, 5000));
  for (std::size_t i = 0; i < depth.size(); i += 17) depth[i] = T(0);  // holes
  const double scale = std::is_floating_point<T>::value ? 1.0 : 0.001;
  doorgeom::point_cloud out;
  for (auto _ : state) {
    doorgeom::depth_to_cloud(doorgeom::make_view(depth, w, h), cam, scale, out);
    keep(out.points.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * w * h);
}

#ifdef DOORGEOM_HAVE_OPENCV
// --- OpenCV peer: IoU from cv::intersectConvexConvex and cv::contourArea -------------------------

double opencv_iou(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b,
                  std::vector<cv::Point2f>& scratch) {
  const double inter = double(cv::intersectConvexConvex(a, b, scratch, true));
  const double uni = cv::contourArea(a) + cv::contourArea(b) - inter;
  return uni > 0 ? inter / uni : 0.0;
}

std::vector<cv::Point2f> to_cv(const doorgeom::quad<float>& q) {
  std::vector<cv::Point2f> out;
  for (const auto& p : q) out.emplace_back(p.x(), p.y());
  return out;
}

void bm_quad_iou_opencv(benchmark::State& state) {
  // cv::intersectConvexConvex needs convex corner order: bow-tie corners go through
  // cv::convexHull first (inside the timed loop, as doorgeom's own ordering is).
  const bool bow_tie = state.range(0) != 0;
  const auto q = random_quad_pairs<float>(kBatch, bow_tie, 9);
  std::vector<std::vector<cv::Point2f>> a, b;
  for (std::size_t i = 0; i < kBatch; ++i) {
    a.push_back(to_cv(q.a[i]));
    b.push_back(to_cv(q.b[i]));
  }
  std::vector<cv::Point2f> scratch, ha, hb;
  double max_diff = 0, mean = 0;
  for (std::size_t i = 0; i < kBatch; ++i) {
    double v;
    if (bow_tie) {
      cv::convexHull(a[i], ha);
      cv::convexHull(b[i], hb);
      v = opencv_iou(ha, hb, scratch);
    } else {
      v = opencv_iou(a[i], b[i], scratch);
    }
    max_diff = std::max(max_diff, std::abs(v - double(doorgeom::iou(q.a[i], q.b[i]))));
  }
  for (auto _ : state) {
    double acc = 0;
    for (std::size_t i = 0; i < kBatch; ++i) {
      if (bow_tie) {
        cv::convexHull(a[i], ha);
        cv::convexHull(b[i], hb);
        acc += opencv_iou(ha, hb, scratch);
      } else {
        acc += opencv_iou(a[i], b[i], scratch);
      }
    }
    keep(acc);
    mean = acc / kBatch;
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kBatch));
  state.counters["mean_iou"] = mean;
  state.counters["max_abs_diff"] = max_diff;
  state.SetLabel(bow_tie ? "bow-tie corners (cv::convexHull first)" : "convex corners");
}
BENCHMARK(bm_quad_iou_opencv)->Arg(0)->Arg(1);
#endif

}  // namespace

BENCHMARK_TEMPLATE(bm_segment_point_distances, float);
BENCHMARK_TEMPLATE(bm_segment_point_distances, double);
BENCHMARK_TEMPLATE(bm_segment_pair_measures, float);
BENCHMARK_TEMPLATE(bm_segment_pair_measures, double);
BENCHMARK_TEMPLATE(bm_line_intersection, float);
BENCHMARK_TEMPLATE(bm_line_intersection, double);
BENCHMARK_TEMPLATE(bm_segment_intersection, float);
BENCHMARK_TEMPLATE(bm_segment_intersection, double);
BENCHMARK_TEMPLATE(bm_extend_to_line, double);
BENCHMARK_TEMPLATE(bm_quad_iou, float)->Arg(0)->Arg(1);
BENCHMARK_TEMPLATE(bm_quad_iou, double)->Arg(0)->Arg(1);
BENCHMARK_TEMPLATE(bm_polygon_iou, double);
BENCHMARK_TEMPLATE(bm_convex_hull, double)->RangeMultiplier(4)->Range(16, 16384);
BENCHMARK_TEMPLATE(bm_union_area, double)->RangeMultiplier(2)->Range(2, 16);
BENCHMARK_TEMPLATE(bm_fit_plane, float)->RangeMultiplier(16)->Range(64, 307200);
BENCHMARK_TEMPLATE(bm_fit_plane, double)->RangeMultiplier(16)->Range(64, 307200);
BENCHMARK_TEMPLATE(bm_depth_to_cloud, float)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(bm_depth_to_cloud, std::uint16_t)->Unit(benchmark::kMicrosecond);
