// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Depth images for doorgeom's tools (never for the library, which does no I/O): PFM (float
// metres, one channel, as doorgeom-synth writes) and 16-bit PNG (millimetres). Missing depth
// (NaN in PFM, 0 in PNG) comes back as NaN. Declared sizes are checked against a pixel limit and
// against the bytes in the file before anything is allocated.

#include <cstddef>
#include <string>

#include <doorgeom/core/image_view.hpp>

namespace doorgeom::tool {

/// Largest image the tools decode unless told otherwise (100 megapixels).
inline constexpr std::size_t default_max_pixels = 100'000'000;

/// Read a depth image in metres: `.pfm` (grayscale "Pf", either byte order, rows stored bottom to
/// top as the format says) or a 16-bit one-channel PNG in millimetres. False with a one-line
/// reason naming the file in `error` when it cannot be read.
bool read_depth(const std::string& path, doorgeom::image<float>& out, std::string& error,
                std::size_t max_pixels = default_max_pixels);

/// PFM bytes of a float image ("Pf", little-endian, rows bottom to top; NaN kept).
std::string pfm_bytes(doorgeom::image_view<const float> img);

}  // namespace doorgeom::tool
