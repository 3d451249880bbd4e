// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Writes benchmark inputs and doorgeom's outputs to $DOORGEOM_PEER_DIR (when set) so that the
// scikit-learn peer scripts in bench/peers/ run on exactly the same data. Outside timed loops.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace doorgeom_bench {
// Opens $DOORGEOM_PEER_DIR/name for writing, or returns null when the variable is unset.
inline std::FILE* open_peer_file(const std::string& name) {
  const char* dir = std::getenv("DOORGEOM_PEER_DIR");
  if (!dir || !*dir) return nullptr;
  return std::fopen((std::string(dir) + "/" + name).c_str(), "w");
}
}  // namespace doorgeom_bench
