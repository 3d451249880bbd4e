// SPDX-License-Identifier: BSD-3-Clause
// Must NOT compile: the point type is not adapted.
#include <vector>

#include <doorgeom/core/cloud_view.hpp>

struct unregistered {
  float x, y, z;
};

int main() {
  std::vector<unregistered> pts(3);
  auto v = doorgeom::make_cloud_view(pts);
  return static_cast<int>(v.size());
}
