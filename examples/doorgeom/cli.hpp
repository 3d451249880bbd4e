// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The `doorgeom` command-line tool: subcommands register themselves from their own source files
// (examples/doorgeom/cmd_*.cpp), so adding one touches no shared file.
//
// Exit status: 0 success, 2 unreadable input or bad parameter (one clear line on stderr), 1 other
// failure.

#include <string>
#include <vector>

namespace doorgeom::tool {

struct command {
  std::string name;     ///< one or two words, e.g. "segments" or "detect lines"
  std::string usage;    ///< arguments after the name, e.g. "IMAGE [--csv OUT]"
  std::string summary;  ///< one line
  int (*run)(const std::vector<std::string>& args);  ///< arguments after the name
};

std::vector<command>& commands();

struct register_command {
  explicit register_command(command c) { commands().push_back(std::move(c)); }
};

/// Thrown by subcommands for bad input: main prints "doorgeom: <what>" and exits with 2.
struct usage_error {
  std::string what;
};

}  // namespace doorgeom::tool
