// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Inputs, results and workspace of the hallway doorway detector (hallway-doorway-depth-colour).
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "doorgeom/cluster/kmeans.hpp"
#include "doorgeom/core/camera.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/image/gaussian.hpp"
#include "doorgeom/profile/depth_profile.hpp"
#include "doorgeom/profile/line_models.hpp"
#include "doorgeom/profile/ncc.hpp"

namespace doorgeom {

/// A rectangle of colour pixels [x0, x1) x [y0, y1).
struct pixel_box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// One frame of a sweep.
struct hallway_frame {
  rgb8_view colour;                ///< 8-bit colour frame (RGB or BGR, 3 channels)
  image_view<const float> depth;   ///< depth in metres (NaN or <= 0: missing), any size
  std::vector<pixel_box> markers;  ///< optional marker regions in colour pixels (§4.5)
};

/// The depth camera's calibration relative to the colour camera.
struct depth_calibration {
  pinhole_camerad depth_camera;  ///< intrinsics of the depth image
  Eigen::Isometry3d T_camera_depth =
      Eigen::Isometry3d::Identity();  ///< depth frame -> colour frame
};

/// A sweep: frames in capture order (§4.1.1.2) and the cameras.
struct hallway_sweep {
  std::vector<hallway_frame> frames;
  pinhole_camerad colour_camera;  ///< intrinsics of the colour frames (metres along the wall)
  std::optional<depth_calibration> calibration;  ///< none: depth is scaled (§4.2.1.1)
};

/// A doorway found on the panorama (§4.7.4).
struct hallway_doorway {
  int x0_px = 0, x1_px = 0;   ///< panorama columns [x0, x1)
  double x0_m = 0, x1_m = 0;  ///< the same along the wall, m from panorama column 0
  double depth_offset_m = 0;  ///< how much deeper than its neighbours (the smaller offset), m
  double delta_e = 0;         ///< colour difference to its neighbours (the smaller one)
  int region = 0;             ///< index into the segmentation's regions
};

/// A region that was deeper than its neighbours but failed a rule.
struct hallway_rejection {
  int x0_px = 0, x1_px = 0;
  double depth_offset_m = 0, delta_e = 0;
  const char* reason = "";  ///< the rule: "same colour as its neighbours", "not deeper ..."
};

/// Everything the detector measured.
struct hallway_doorway_result {
  int direction = 0;                 ///< +1 left to right, -1 right to left, 0: fewer than 2 frames
  std::vector<double> offsets_px;    ///< dx per consecutive pair, colour px (positive: frame k+1
                                     ///< shows the wall further to the right)
  std::vector<double> offsets_y_px;  ///< dy per pair (positive: the wall further down)
  std::vector<double> scores;        ///< NCC score per pair (NaN: not registered)
  std::vector<double> peak_widths_px;      ///< width of each pair's NCC peak, px
  std::vector<std::uint8_t> ambiguous;     ///< 1: the pair's offset is the sweep's median
  std::vector<int> frame_x, frame_y;       ///< placement of each frame in the panorama, px
  std::vector<double> gains;               ///< exposure gain applied to each frame (1: none)
  int width = 0, height = 0;               ///< panorama size, px
  std::vector<std::uint8_t> panorama_rgb;  ///< width x height x 3, RGB (0 where no frame)
  image<float> panorama_depth;             ///< width x height, m (NaN: none)
  double wall_depth_m = 0;                 ///< median of the depth graph (metres per column)
  depth_profile profile;                   ///< §4.7.2 depth graph
  profile_segmentation segmentation;       ///< deviation windows and regions
  line_model_result lines;                 ///< §4.7.3 line models
  std::vector<float> region_colours;       ///< dominant RGB per region (3 per region)
  std::vector<hallway_doorway> doorways;
  std::vector<hallway_rejection> rejected;
  void clear() {
    direction = 0;
    offsets_px.clear();
    offsets_y_px.clear();
    scores.clear();
    peak_widths_px.clear();
    ambiguous.clear();
    frame_x.clear();
    frame_y.clear();
    gains.clear();
    width = height = 0;
    panorama_rgb.clear();
    panorama_depth.resize(0, 0);
    wall_depth_m = 0;
    profile.clear();
    segmentation.clear();
    lines.clear();
    region_colours.clear();
    doorways.clear();
    rejected.clear();
  }
};

/// Caller-owned scratch of the detector.
struct hallway_doorway_workspace {
  std::vector<image<float>> grey;                 ///< blurred grey frames (float)
  std::vector<image<float>> coarse;               ///< grey frames reduced by pyramid_factor
  std::vector<image<float>> depth;                ///< depth registered to the colour frames
  std::vector<std::vector<std::uint8_t>> colour;  ///< colour frames as RGB (blurred when asked)
  image<float> depth_tmp;                         ///< median output at depth resolution
  image<std::uint8_t> plane_in, plane_out;        ///< one colour channel for the blur
  std::vector<float> scratch;                     ///< medians, samples
  std::vector<std::uint8_t> covered;              ///< panorama coverage
  gaussian_workspace blur;
  ncc_workspace ncc;
  ncc_result match, match2;
  image<float> templ;
  kmeans_workspace km;
  kmeans_result km_out;
  line_model_workspace lines;
};

}  // namespace doorgeom
