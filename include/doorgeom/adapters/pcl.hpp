// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Opt-in PCL adapter: `pcl::PointCloud<PointT>` -> cloud_view without a copy, for any PCL point
/// type with float x, y, z members (PointXYZ, PointXYZRGB, PointNormal, ...). Organized clouds
/// (height > 1) stay organized. Only this header includes PCL; it is not part of doorgeom.hpp.

#include <cstddef>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "doorgeom/core/cloud_view.hpp"

namespace doorgeom {

/// Zero-copy view of a PCL cloud.
template <class PointT>
inline cloud_view view_of(const pcl::PointCloud<PointT>& cloud) {
  if (cloud.points.empty()) return {};
  const auto* first = &cloud.points[0];
  const auto* base = reinterpret_cast<const unsigned char*>(first);
  const auto x_off = reinterpret_cast<const unsigned char*>(&first->x) - base;
  const bool organized =
      cloud.height > 1 && std::size_t(cloud.width) * cloud.height == cloud.size();
  return cloud_view(base + x_off, cloud.size(), static_cast<std::ptrdiff_t>(sizeof(PointT)),
                    sizeof(float), organized ? cloud.width : 0, organized ? cloud.height : 0);
}

/// Copy a cloud view into a PCL cloud (NaN points kept, organization kept).
inline pcl::PointCloud<pcl::PointXYZ> to_pcl(const cloud_view& v) {
  pcl::PointCloud<pcl::PointXYZ> out;
  out.resize(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto p = v[i];
    out.points[i].x = p.x();
    out.points[i].y = p.y();
    out.points[i].z = p.z();
  }
  out.width = static_cast<std::uint32_t>(v.width());
  out.height = static_cast<std::uint32_t>(v.height());
  out.is_dense = false;
  return out;
}

}  // namespace doorgeom
