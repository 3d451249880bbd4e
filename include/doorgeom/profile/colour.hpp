// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Colour differences: the RGB delta-E of hallway-doorway-depth-colour §3.3.2 and §4.7.4 (the
/// Euclidean distance of two RGB triples, which the paper notes "does not actually take into
/// account the actual perceptual difference"), CIELAB from sRGB, CIE76 and CIEDE2000.
///
/// - sRGB (IEC 61966-2-1) 8-bit values -> linear -> CIE XYZ (D65, the sRGB matrix) -> CIELAB
///   (CIE 15:2004) with the D65 white Xn = 0.95047, Yn = 1, Zn = 1.08883.
/// - CIEDE2000 follows Sharma, Wu and Dalal, "The CIEDE2000 color-difference formula:
///   implementation notes, supplementary test data, and mathematical observations", Color
///   Research and Application 30(1), 2005, equations (1)-(21), including their notes: h' = 0
///   when a' = b' = 0; the mean hue is the plain sum when either chroma is zero; atan2 in
///   degrees in [0, 360). Parametric factors kL = kC = kH = 1 by default.
#include <array>
#include <cmath>

namespace doorgeom {

/// A CIELAB colour (L* in [0, 100]).
struct lab_colour {
  double L = 0, a = 0, b = 0;
};

/// RGB delta-E of the hallway paper §3.3.2: sqrt((R1-R2)^2 + (G1-G2)^2 + (B1-B2)^2), in the units
/// of the inputs (8-bit levels for 8-bit colours).
inline double delta_e_rgb(const std::array<double, 3>& c1,
                          const std::array<double, 3>& c2) noexcept {
  const double dr = c1[0] - c2[0], dg = c1[1] - c2[1], db = c1[2] - c2[2];
  return std::sqrt(dr * dr + dg * dg + db * db);
}

/// sRGB (8-bit scale, 0-255, may be fractional) to CIELAB (D65).
inline lab_colour srgb_to_lab(const std::array<double, 3>& rgb) noexcept {
  auto lin = [](double v) {
    v = std::fmin(std::fmax(v / 255.0, 0.0), 1.0);
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double r = lin(rgb[0]), g = lin(rgb[1]), b = lin(rgb[2]);
  const double X = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
  const double Y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const double Z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
  auto f = [](double t) {
    const double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(X / 0.95047), fy = f(Y / 1.0), fz = f(Z / 1.08883);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

/// CIE76 delta-E*ab: the Euclidean distance in CIELAB.
inline double delta_e_76(const lab_colour& c1, const lab_colour& c2) noexcept {
  const double dl = c1.L - c2.L, da = c1.a - c2.a, db = c1.b - c2.b;
  return std::sqrt(dl * dl + da * da + db * db);
}

/// CIEDE2000 colour difference (Sharma, Wu and Dalal 2005, eqs. (1)-(21); file comment).
inline double ciede2000(const lab_colour& c1, const lab_colour& c2, double kL = 1, double kC = 1,
                        double kH = 1) noexcept {
  const double pi = 3.14159265358979323846;
  const double deg = 180.0 / pi, rad = pi / 180.0;
  const double C1 = std::hypot(c1.a, c1.b), C2 = std::hypot(c2.a, c2.b);
  const double Cm = 0.5 * (C1 + C2);
  const double Cm7 = std::pow(Cm, 7.0);
  const double G = 0.5 * (1 - std::sqrt(Cm7 / (Cm7 + std::pow(25.0, 7.0))));
  const double a1 = (1 + G) * c1.a, a2 = (1 + G) * c2.a;
  const double Cp1 = std::hypot(a1, c1.b), Cp2 = std::hypot(a2, c2.b);
  auto hue = [&](double b, double a) {
    if (a == 0 && b == 0) return 0.0;
    double h = std::atan2(b, a) * deg;
    return h < 0 ? h + 360 : h;
  };
  const double h1 = hue(c1.b, a1), h2 = hue(c2.b, a2);
  const double dL = c2.L - c1.L, dC = Cp2 - Cp1;
  double dh = 0;
  if (Cp1 * Cp2 != 0) {
    dh = h2 - h1;
    if (dh > 180)
      dh -= 360;
    else if (dh < -180)
      dh += 360;
  }
  const double dH = 2 * std::sqrt(Cp1 * Cp2) * std::sin(0.5 * dh * rad);
  const double Lm = 0.5 * (c1.L + c2.L), Cpm = 0.5 * (Cp1 + Cp2);
  double hm = h1 + h2;
  if (Cp1 * Cp2 != 0) {
    if (std::fabs(h1 - h2) <= 180)
      hm = 0.5 * (h1 + h2);
    else if (h1 + h2 < 360)
      hm = 0.5 * (h1 + h2 + 360);
    else
      hm = 0.5 * (h1 + h2 - 360);
  }
  const double T = 1 - 0.17 * std::cos((hm - 30) * rad) + 0.24 * std::cos(2 * hm * rad) +
                   0.32 * std::cos((3 * hm + 6) * rad) - 0.20 * std::cos((4 * hm - 63) * rad);
  const double dtheta = 30 * std::exp(-((hm - 275) / 25) * ((hm - 275) / 25));
  const double Cpm7 = std::pow(Cpm, 7.0);
  const double RC = 2 * std::sqrt(Cpm7 / (Cpm7 + std::pow(25.0, 7.0)));
  const double L50 = (Lm - 50) * (Lm - 50);
  const double SL = 1 + 0.015 * L50 / std::sqrt(20 + L50);
  const double SC = 1 + 0.045 * Cpm, SH = 1 + 0.015 * Cpm * T;
  const double RT = -std::sin(2 * dtheta * rad) * RC;
  const double tl = dL / (kL * SL), tc = dC / (kC * SC), th = dH / (kH * SH);
  return std::sqrt(tl * tl + tc * tc + th * th + RT * tc * th);
}

/// CIEDE2000 between two sRGB colours (8-bit scale): the doorgeom colour test's improvement over
/// the RGB delta-E.
inline double delta_e_2000_srgb(const std::array<double, 3>& c1,
                                const std::array<double, 3>& c2) noexcept {
  return ciede2000(srgb_to_lab(c1), srgb_to_lab(c2));
}

}  // namespace doorgeom
