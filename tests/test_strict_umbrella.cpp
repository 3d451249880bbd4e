// SPDX-License-Identifier: BSD-3-Clause
// Compiled with -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror: the umbrella header and a
// few instantiations of its templates (float and double) must be warning-free.
#include <doorgeom/doorgeom.hpp>

#include <cstdio>
#include <vector>

template <class S>
static S exercise() {
  using namespace doorgeom;
  const segment<S> s(S(0), S(0), S(3), S(4)), t(S(1), S(0), S(1), S(5));
  S acc = length(s) + angle_between(s, t) + distance_to_segment(vec2<S>(S(1), S(1)), s);
  if (auto p = intersect(line<S>::through(s), line<S>::through(t))) acc += p->x();
  const quad<S> q{{{S(0), S(0)}, {S(1), S(1)}, {S(1), S(0)}, {S(0), S(1)}}};  // bow-tie
  acc += iou(q, q);
  polygon<S> poly(q.begin(), q.end());
  acc += area(convex_hull(poly));
  std::vector<vec3<S>> pts{vec3<S>(S(0), S(0), S(1)), vec3<S>(S(1), S(0), S(1)),
                           vec3<S>(S(0), S(1), S(1))};
  if (auto f = fit_plane<S>(pts.begin(), pts.end())) acc += f->model.d;
  pinhole_camera<S> cam;
  acc += cam.unproject(vec2<S>(S(10), S(20)), S(2)).z();
  random_engine rng(7);
  acc += rng.uniform(S(0), S(1));
  acc += rng.normal(S(0), S(1));
  return acc;
}

int main() {
  const double a = exercise<double>();
  const float b = exercise<float>();
  std::vector<float> depth(4, 1.0f);
  const auto cloud =
      doorgeom::depth_to_cloud(doorgeom::make_view(depth, 2, 2), doorgeom::pinhole_camera<float>{});
  const auto scores = doorgeom::pair_scores({0, 0, 1}, {0, 0, 1});
  std::printf("strict umbrella ok %g %g %zu %g\n", a, static_cast<double>(b), cloud.points.size(),
              scores.f1);
  return 0;
}
