// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The `doorgeom` command-line tool: subcommands register themselves from their own source files
// (examples/doorgeom/cmd_*.cpp), so adding one touches no shared file.
//
// Exit status: 0 success, 2 unreadable input or bad parameter (one clear line on stderr), 1 other
// failure.

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "progress.hpp"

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

/// Parses a command's arguments (those after its words) with CLI11. Returns false when --help was
/// asked for: the help, with every option's default, is then on stdout and the command returns 0.
/// A usage error throws usage_error with CLI11's one-line message.
inline bool parse_args(CLI::App& app, const std::vector<std::string>& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 consumes from the back
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return false;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return false;
  } catch (const CLI::ParseError& e) {
    throw usage_error{std::string(e.what()) + " (see " + app.get_name() + " --help)"};
  }
  return true;
}

/// The value of a --max-pixels option: a positive integer (digits only); usage_error otherwise.
inline std::size_t parse_max_pixels(const std::string& v) {
  std::size_t n = 0;
  bool ok = !v.empty() && v.size() <= 19;
  for (const char c : v) ok = ok && c >= '0' && c <= '9';
  if (ok) n = static_cast<std::size_t>(std::stoull(v));
  if (!ok || n == 0) throw usage_error{"--max-pixels must be a positive integer, not '" + v + "'"};
  return n;
}

/// The presets every detect and eval command offers, spelled the same everywhere.
inline const char* preset_help() {
  return "parameter preset: improved (doorgeom's recommended defaults) or paper (the paper's "
         "method exactly)";
}

/// Throws usage_error unless `preset` is "paper" or "improved".
inline void check_preset(const std::string& preset) {
  if (preset != "paper" && preset != "improved")
    throw usage_error{"--preset must be paper or improved, not '" + preset + "'"};
}

/// Adds the --max-pixels option (a positive integer; checked by parse_max_pixels).
inline void add_max_pixels(CLI::App& app, std::string& value) {
  app.add_option("--max-pixels", value,
                 "refuse images with more pixels than this (checked before anything is decoded)");
}

/// Settings every command's CLI11 app shares: help shows each option's default.
///   CLI::App app{"Detect open doors and doorways", "doorgeom detect rgbd"};
///   tool::init_app(app);
///   app.add_option("RGB", rgb_path, "colour image")->required();
///   if (!tool::parse_args(app, args)) return 0;
inline void init_app(CLI::App& app) {
  app.option_defaults()->always_capture_default();
}

}  // namespace doorgeom::tool
