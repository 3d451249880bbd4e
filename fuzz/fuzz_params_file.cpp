// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the line-door parameter-file reader (examples/doorgeom/line_door_options.hpp:
// nlohmann-json, checked conversions, the params' validate()) on arbitrary file contents. Every
// rejection must be a usage_error or a std::invalid_argument (exit status 2 in the tool).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "line_door_options.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/doorgeom_fuzz_params_" + std::to_string(::getpid());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const auto o = doorgeom::tool::load_line_door_options(path);
    o.doors.validate();
  } catch (const doorgeom::tool::usage_error&) {
  } catch (const std::invalid_argument&) {
  }
  std::remove(path.c_str());
  return 0;
}
