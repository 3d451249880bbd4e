// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Sobel gradients (3x3 aperture): the image derivatives that Canny thresholds
/// (monocular-depth thesis §4.2.2) and their magnitude and orientation.
///
///   G_x = [-1 0 1; -2 0 2; -1 0 1] * I,   G_y = [-1 -2 -1; 0 0 0; 1 2 1] * I   (y down)
///   |G|_1 = |G_x| + |G_y|,   |G|_2 = sqrt(G_x^2 + G_y^2),   theta = atan2(G_y, G_x) in (-pi, pi]
///
/// Borders replicate the edge pixel (as OpenCV's Canny does). `uint8_t` input gives exact
/// `int16_t` derivatives (OpenCV's CV_16S); `uint16_t` and `float` give `float`. For `float`, NaN
/// is "no data": a derivative whose 3x3 window holds a NaN is NaN.

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"

namespace doorgeom {

/// The derivative type of `sobel` for pixel type T: int16_t for uint8_t, float otherwise.
template <class T>
using sobel_value_t = std::conditional_t<std::is_same<T, std::uint8_t>::value, std::int16_t, float>;

/// Gradient norm of Canny (OpenCV's `L2gradient` flag).
enum class gradient_norm {
  l1,  ///< |G_x| + |G_y|
  l2   ///< sqrt(G_x^2 + G_y^2)
};

/// Magnitude and orientation images of `sobel_gradient`.
struct gradient_image {
  image<float> magnitude;    ///< |G| in the chosen norm (grey levels per pixel, x8 Sobel gain)
  image<float> orientation;  ///< atan2(G_y, G_x), radians in (-pi, pi], y down
};

/// 3x3 Sobel derivatives of `src` into `gx`, `gy` (same size as src). Throws on a size mismatch.
template <class T>
inline void sobel(image_view<const T> src, image_view<sobel_value_t<T>> gx,
                  image_view<sobel_value_t<T>> gy) {
  using G = sobel_value_t<T>;
  static_assert(std::is_same<T, std::uint8_t>::value || std::is_same<T, std::uint16_t>::value ||
                    std::is_same<T, float>::value,
                "doorgeom: sobel supports uint8_t, uint16_t and float");
  DOORGEOM_CHECK(gx.width() == src.width() && gx.height() == src.height() &&
                     gy.width() == src.width() && gy.height() == src.height(),
                 "sobel: gx and gy must have the size of src");
  const int w = src.width(), h = src.height();
  if (src.empty()) return;
  using A = std::conditional_t<std::is_same<G, std::int16_t>::value, int, float>;
  for (int y = 0; y < h; ++y) {
    const T* up = src.row(y > 0 ? y - 1 : 0);
    const T* mid = src.row(y);
    const T* dn = src.row(y + 1 < h ? y + 1 : h - 1);
    G* ox = gx.row(y);
    G* oy = gy.row(y);
    auto at = [w](const T* r, int x) -> A {
      return static_cast<A>(r[x < 0 ? 0 : (x >= w ? w - 1 : x)]);
    };
    // Border columns with clamping, the interior without.
    auto one = [&](int x) {
      const A a = at(up, x - 1), b = at(up, x), c = at(up, x + 1);
      const A d = at(mid, x - 1), f = at(mid, x + 1);
      const A g = at(dn, x - 1), hh = at(dn, x), i = at(dn, x + 1);
      ox[x] = static_cast<G>((c + A(2) * f + i) - (a + A(2) * d + g));
      oy[x] = static_cast<G>((g + A(2) * hh + i) - (a + A(2) * b + c));
    };
    one(0);
    for (int x = 1; x + 1 < w; ++x) {
      const A a = A(up[x - 1]), b = A(up[x]), c = A(up[x + 1]);
      const A d = A(mid[x - 1]), f = A(mid[x + 1]);
      const A g = A(dn[x - 1]), hh = A(dn[x]), i = A(dn[x + 1]);
      ox[x] = static_cast<G>((c + A(2) * f + i) - (a + A(2) * d + g));
      oy[x] = static_cast<G>((g + A(2) * hh + i) - (a + A(2) * b + c));
    }
    if (w > 1) one(w - 1);
    if constexpr (std::is_same<T, float>::value) {
      // The centre pixel does not enter the Sobel sums; NaN there still means no data.
      for (int x = 0; x < w; ++x)
        if (std::isnan(mid[x])) ox[x] = oy[x] = std::numeric_limits<float>::quiet_NaN();
    }
  }
}

/// Sobel magnitude (norm `norm`) and orientation of `src` (allocates the two images).
template <class T>
[[nodiscard]] inline gradient_image sobel_gradient(image_view<const T> src,
                                                   gradient_norm norm = gradient_norm::l2) {
  using G = sobel_value_t<T>;
  image<G> gx(src.width(), src.height()), gy(src.width(), src.height());
  sobel<T>(src, gx.view(), gy.view());
  gradient_image out;
  out.magnitude.resize(src.width(), src.height());
  out.orientation.resize(src.width(), src.height());
  for (int y = 0; y < src.height(); ++y)
    for (int x = 0; x < src.width(); ++x) {
      const float a = static_cast<float>(gx(x, y)), b = static_cast<float>(gy(x, y));
      out.magnitude(x, y) =
          norm == gradient_norm::l1 ? std::abs(a) + std::abs(b) : std::hypot(a, b);
      out.orientation(x, y) = std::atan2(b, a);
    }
  return out;
}

}  // namespace doorgeom
