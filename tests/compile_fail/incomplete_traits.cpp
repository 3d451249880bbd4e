// SPDX-License-Identifier: BSD-3-Clause
// Must NOT compile: the specialization forgets z().
#include <vector>

#include <doorgeom/core/cloud_view.hpp>

struct half_point {
  float x, y, z;
};
namespace doorgeom {
template <>
struct point_traits<half_point> {
  using scalar = float;
  static float x(const half_point& p) { return p.x; }
  static float y(const half_point& p) { return p.y; }
};
}  // namespace doorgeom

int main() {
  std::vector<half_point> pts(3);
  return static_cast<int>(doorgeom::to_points(pts).size());
}
