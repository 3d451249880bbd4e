// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Depth sensor models for the synthetic scenes: ideal, structured light (PrimeSense / Kinect v1,
/// the sensor of door-leaf-detection-3d-sensor §II-A), a low-resolution time-of-flight camera
/// beside a VGA colour camera (the DepthSense 311 of hallway-doorway-depth-colour §4, 120 x 120
/// depth) and an "estimated monocular depth" model standing in for a depth network such as
/// ZoeDepth (monocular-depth-door-detection-thesis §3).
///
/// Depth is z along the depth camera's optical axis in metres; a missing measurement is NaN
/// (the float convention of ROS REP 118). Every random draw goes through doorgeom::random_engine,
/// so a sensor with the same seed gives the same image.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "doorgeom/core/camera.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/random.hpp"
#include "doorgeom/synth/scene.hpp"

namespace doorgeom::synth {

enum class sensor_kind : std::uint8_t {
  ideal,             ///< exact z for every pixel, registered to the colour camera
  structured_light,  ///< PrimeSense / Kinect v1, registered to the colour camera
  tof,               ///< low-resolution time-of-flight camera beside the colour camera
  monocular,         ///< depth estimated from the colour image by a network
};

inline const char* to_string(sensor_kind k) noexcept {
  switch (k) {
    case sensor_kind::ideal:
      return "ideal";
    case sensor_kind::structured_light:
      return "structured_light";
    case sensor_kind::tof:
      return "tof";
    case sensor_kind::monocular:
      return "monocular";
  }
  return "ideal";
}

/// PrimeSense-like structured light. Noise: the axial model of Nguyen, Izadi and Lovell (3DIMPVT
/// 2012) for Kinect v1, sigma_z(z) = 0.0012 + 0.0019 (z - 0.4)^2 m; depth from disparity
/// quantised to 1/8 pixel with baseline 7.5 cm (z = f b / d).
struct structured_light_params {
  double min_range = 0.5;           ///< m; nearer surfaces give no depth
  double max_range = 4.5;           ///< m; farther surfaces give no depth
  double sigma_a = 0.0012;          ///< sigma_z = sigma_a + sigma_b (z - sigma_z0)^2, m
  double sigma_b = 0.0019;          ///< 1/m
  double sigma_z0 = 0.4;            ///< m
  double baseline = 0.075;          ///< projector-camera baseline b, m
  double subpixel = 8.0;            ///< disparity resolution: 1/subpixel pixel
  double max_incidence_deg = 78.0;  ///< grazing angle beyond which the pattern is lost, deg
  bool drop_glass = true;           ///< no depth on glass (door-leaf-detection-3d-sensor §V)
  bool drop_metal = true;     ///< no depth on specular metal, e.g. chrome handles (§V, Fig. 10)
  double edge_dropout = 0.5;  ///< probability of losing a pixel next to a depth jump
  double edge_jump = 0.05;    ///< relative depth jump that counts as an edge
};

/// A DepthSense-311-like time-of-flight camera: 120 x 120 depth beside the VGA colour camera,
/// short range when USB powered (hallway-doorway-depth-colour §4.1: "cannot perceive any depth
/// data further than 1 meter"). Mixed pixels at depth discontinuities ("flying pixels") come from
/// averaging 2 x 2 sub-rays per pixel.
struct tof_params {
  int width = 120;   ///< depth image width, px
  int height = 120;  ///< depth image height, px
  double hfov_deg =
      57.3;  ///< horizontal (and, square pixels, vertical) field of view, deg (DS311 data sheet)
  double min_range = 0.15;       ///< m
  double max_range = 1.2;        ///< m
  double sigma_relative = 0.01;  ///< noise standard deviation as a fraction of z
  double baseline = 0.025;       ///< offset of the depth camera to the colour camera's right, m
};

/// Depth estimated from one colour image (ZoeDepth stand-in): smooth, blurred across edges,
/// scaled and biased, with a low-frequency error field.
struct monocular_params {
  double blur_sigma_px = 5.0;  ///< edge blur, px (at 640 px image width; scaled with the width)
  double scale_min = 0.85;     ///< global scale error drawn from [scale_min, scale_max]
  double scale_max = 1.2;
  double bias_max = 0.15;         ///< global offset drawn from [-bias_max, bias_max], m
  double field_amplitude = 0.06;  ///< relative amplitude of the smooth error field
  double max_depth = 10.0;        ///< predictions are clamped to this, m
  double sigma_relative = 0.005;  ///< per-pixel noise as a fraction of z
};

/// Which sensor renders the depth, with each model's parameters.
struct sensor_model {
  sensor_kind kind = sensor_kind::ideal;
  structured_light_params structured_light;
  tof_params tof;
  monocular_params monocular;
};

namespace sensors {
inline sensor_model ideal() {
  return sensor_model{};
}
inline sensor_model structured_light() {
  sensor_model s;
  s.kind = sensor_kind::structured_light;
  return s;
}
inline sensor_model tof() {
  sensor_model s;
  s.kind = sensor_kind::tof;
  return s;
}
inline sensor_model monocular() {
  sensor_model s;
  s.kind = sensor_kind::monocular;
  return s;
}
}  // namespace sensors

/// What the renderer knows about each depth pixel before a sensor model is applied.
struct depth_sample {
  float z = std::numeric_limits<float>::quiet_NaN();  ///< exact z, m (NaN: nothing hit)
  float cos_incidence = 1.0f;                         ///< |cos| of the angle between ray and normal
  finish kind = finish::matte;                        ///< surface finish hit
};

namespace detail {

/// Separable Gaussian blur of a float image in place (NaN-free input); sigma <= 0 does nothing.
inline void gaussian_blur(std::vector<float>& img, int w, int h, int channels, double sigma) {
  if (!(sigma > 0.05) || w <= 0 || h <= 0) return;
  const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<float> k(static_cast<std::size_t>(2 * r + 1));
  double sum = 0;
  for (int i = -r; i <= r; ++i) {
    const double v = std::exp(-0.5 * double(i * i) / (sigma * sigma));
    k[static_cast<std::size_t>(i + r)] = static_cast<float>(v);
    sum += v;
  }
  for (float& v : k) v = static_cast<float>(double(v) / sum);
  std::vector<float> tmp(img.size());
  const std::size_t C = static_cast<std::size_t>(channels);
  if (w > 2 * r && h > 2 * r) {
    // interior without clamping, borders with it
    const std::size_t W = static_cast<std::size_t>(w);
    for (int y = 0; y < h; ++y) {
      const float* src = img.data() + static_cast<std::size_t>(y) * W * C;
      float* dst = tmp.data() + static_cast<std::size_t>(y) * W * C;
      for (int x = 0; x < w; ++x)
        for (std::size_t c = 0; c < C; ++c) {
          float acc = 0;
          if (x >= r && x < w - r) {
            const float* p = src + (static_cast<std::size_t>(x - r)) * C + c;
            for (int i = 0; i <= 2 * r; ++i)
              acc += k[static_cast<std::size_t>(i)] * p[static_cast<std::size_t>(i) * C];
          } else {
            for (int i = -r; i <= r; ++i)
              acc += k[static_cast<std::size_t>(i + r)] *
                     src[static_cast<std::size_t>(std::clamp(x + i, 0, w - 1)) * C + c];
          }
          dst[static_cast<std::size_t>(x) * C + c] = acc;
        }
    }
    const std::size_t row = W * C;
    for (int y = 0; y < h; ++y) {
      float* dst = img.data() + static_cast<std::size_t>(y) * row;
      for (std::size_t j = 0; j < row; ++j) dst[j] = 0;
      for (int i = -r; i <= r; ++i) {
        const float kv = k[static_cast<std::size_t>(i + r)];
        const float* src = tmp.data() + static_cast<std::size_t>(std::clamp(y + i, 0, h - 1)) * row;
        for (std::size_t j = 0; j < row; ++j) dst[j] += kv * src[j];
      }
    }
    return;
  }
  const auto idx = [&](int x, int y, int c) {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
            static_cast<std::size_t>(x)) *
               static_cast<std::size_t>(channels) +
           static_cast<std::size_t>(c);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        float acc = 0;
        for (int i = -r; i <= r; ++i) {
          const int xx = std::clamp(x + i, 0, w - 1);
          acc += k[static_cast<std::size_t>(i + r)] * img[idx(xx, y, c)];
        }
        tmp[idx(x, y, c)] = acc;
      }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        float acc = 0;
        for (int i = -r; i <= r; ++i) {
          const int yy = std::clamp(y + i, 0, h - 1);
          acc += k[static_cast<std::size_t>(i + r)] * tmp[idx(x, yy, c)];
        }
        img[idx(x, y, c)] = acc;
      }
}

}  // namespace detail

/// Structured-light depth from exact samples (registered, same size). Order of effects: range
/// limits, glass/metal/grazing dropouts, axial noise, disparity quantisation, edge dropouts.
/// `fx` is the depth camera's focal length in pixels (for the disparity).
inline void apply_structured_light(const std::vector<depth_sample>& in, int w, int h, double fx,
                                   const structured_light_params& p, std::uint64_t seed,
                                   image<float>& out) {
  out.resize(w, h, std::numeric_limits<float>::quiet_NaN());
  random_engine rng(seed);
  const double cos_max = std::cos(deg2rad(p.max_incidence_deg));
  const double fb = fx * p.baseline;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const depth_sample& s = in[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                 static_cast<std::size_t>(x)];
      const double noise =
          rng.normal();  // drawn for every pixel: the sequence does not depend on the scene
      const double z = double(s.z);
      if (!std::isfinite(z) || z < p.min_range || z > p.max_range) continue;
      if (p.drop_glass && s.kind == finish::glass) continue;
      if (p.drop_metal && s.kind == finish::metal) continue;
      if (double(s.cos_incidence) < cos_max) continue;
      const double sigma = p.sigma_a + p.sigma_b * (z - p.sigma_z0) * (z - p.sigma_z0);
      double zn = z + sigma * noise;
      if (p.subpixel > 0 && fb > 0 && zn > 0) {
        const double d = fb / zn;
        const double dq = std::round(d * p.subpixel) / p.subpixel;
        zn = dq > 0 ? fb / dq : std::numeric_limits<double>::quiet_NaN();
      }
      out(x, y) = static_cast<float>(zn);
    }
  if (p.edge_dropout > 0) {
    image<float> src = out;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double u = rng.uniform01();
        const float z = src(x, y);
        if (!std::isfinite(z)) continue;
        bool edge = false;
        const int nx[4] = {x - 1, x + 1, x, x};
        const int ny[4] = {y, y, y - 1, y + 1};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
          const float zz = src(nx[k], ny[k]);
          if (!std::isfinite(zz) || double(std::abs(zz - z)) > p.edge_jump * double(z)) edge = true;
        }
        if (edge && u < p.edge_dropout) out(x, y) = std::numeric_limits<float>::quiet_NaN();
      }
  }
}

/// Time-of-flight depth from 2 x 2 sub-samples per pixel (`in` is (2w) x (2h)): each pixel gets
/// their mean, which is a mixed ("flying") value where the pixel straddles a depth jump; at
/// least 3 of the 4 sub-rays must hit; relative noise; range limits.
inline void apply_tof(const std::vector<depth_sample>& in, int w, int h, const tof_params& p,
                      std::uint64_t seed, image<float>& out) {
  out.resize(w, h, std::numeric_limits<float>::quiet_NaN());
  random_engine rng(seed);
  const std::size_t W2 = static_cast<std::size_t>(2 * w);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double noise = rng.normal();
      double sum = 0;
      int n = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const double z = double(
              in[static_cast<std::size_t>(2 * y + dy) * W2 + static_cast<std::size_t>(2 * x + dx)]
                  .z);
          if (!std::isfinite(z)) continue;
          sum += z;
          ++n;
        }
      if (n < 3) continue;
      // flat pixel: the mean is the exact depth; across a jump the mean is a mixed value between
      // the two surfaces, as a ToF pixel integrates both returns
      const double z = sum / n;
      if (z < p.min_range || z > p.max_range) continue;
      out(x, y) = static_cast<float>(z * (1.0 + p.sigma_relative * noise));
    }
}

/// Estimated monocular depth from the exact registered depth `z` (w x h): blur, global
/// scale/bias, smooth error field, noise, clamping. Pixels without a surface get max_depth.
inline void apply_monocular(const std::vector<depth_sample>& in, int w, int h,
                            const monocular_params& p, std::uint64_t seed, image<float>& out) {
  out.resize(w, h, std::numeric_limits<float>::quiet_NaN());
  if (w <= 0 || h <= 0) return;
  random_engine rng(seed);
  const double scale = rng.uniform(p.scale_min, p.scale_max);
  const double bias = rng.uniform(-p.bias_max, p.bias_max);
  double fa[2], fp[2], ff[2][2];
  for (int k = 0; k < 2; ++k) {
    fa[k] = p.field_amplitude * rng.uniform(0.5, 1.0);
    fp[k] = rng.uniform(0.0, 6.283185307179586);
    ff[k][0] = rng.uniform(0.5, 2.0);
    ff[k][1] = rng.uniform(0.5, 2.0);
  }
  std::vector<float> z(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (std::size_t i = 0; i < z.size(); ++i) {
    const float v = in[i].z;
    z[i] = std::isfinite(v) ? std::min(v, static_cast<float>(p.max_depth))
                            : static_cast<float>(p.max_depth);
  }
  detail::gaussian_blur(z, w, h, 1, p.blur_sigma_px * double(w) / 640.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double fx = double(x) / double(w), fy = double(y) / double(h);
      double field = 1.0;
      for (int k = 0; k < 2; ++k)
        field += fa[k] * std::sin(6.283185307179586 * (ff[k][0] * fx + ff[k][1] * fy) + fp[k]);
      const double zi = double(z[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                 static_cast<std::size_t>(x)]);
      double e = (scale * zi + bias) * field * (1.0 + p.sigma_relative * rng.normal());
      e = std::clamp(e, 0.05, p.max_depth);
      out(x, y) = static_cast<float>(e);
    }
}

}  // namespace doorgeom::synth
