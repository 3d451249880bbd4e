// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the tools' image and depth readers (examples/common/image_io.hpp,
// depth_io.hpp: stb_image behind a declared-size check, PFM) on arbitrary file contents. The
// first byte picks the reader (even: read_image, odd: read_depth of a .pfm or .png); a failure
// must be a `false` with a one-line reason, never a crash or a decode past the pixel limit.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "depth_io.hpp"
#include "image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool depth = data[0] & 1;
  const bool pfm = data[0] & 2;
  static const std::string base = "/tmp/doorgeom_fuzz_image_" + std::to_string(::getpid());
  const std::string path = base + (depth && pfm ? ".pfm" : ".png");
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  std::string error;
  constexpr std::size_t max_pixels = 1u << 22;  // 4 MP: keeps each run fast
  if (depth) {
    doorgeom::image<float> img;
    if (doorgeom::tool::read_depth(path, img, error, max_pixels) &&
        static_cast<std::size_t>(img.width()) * img.height() > max_pixels)
      __builtin_trap();
  } else {
    doorgeom::tool::loaded_image img;
    if (doorgeom::tool::read_image(path, img, error, max_pixels)) {
      if (static_cast<std::size_t>(img.width) * img.height > max_pixels) __builtin_trap();
      (void)doorgeom::tool::to_gray8(img);
    } else if (error.empty() || error.find('\n') != std::string::npos) {
      __builtin_trap();  // the reason is one line
    }
  }
  std::remove(path.c_str());
  return 0;
}
