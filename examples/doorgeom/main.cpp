// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include <doorgeom/version.hpp>

#include "cli.hpp"
#include "output_file.hpp"

namespace doorgeom::tool {
std::vector<command>& commands() {
  static std::vector<command> list;
  return list;
}
}  // namespace doorgeom::tool

namespace {
void print_help() {
  auto cmds = doorgeom::tool::commands();
  std::sort(cmds.begin(), cmds.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::printf("doorgeom %s: door-detection geometry\n\nusage:\n", DOORGEOM_VERSION_STRING);
  for (const auto& c : cmds)
    std::printf("  doorgeom %s %s\n      %s\n", c.name.c_str(), c.usage.c_str(), c.summary.c_str());
}
}  // namespace

int main(int argc, char** argv) {
  using namespace doorgeom::tool;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::printf("doorgeom %s\n", DOORGEOM_VERSION_STRING);
    return 0;
  }
  // Longest match first: "detect lines" before "detect".
  const command* found = nullptr;
  std::size_t words = 0;
  for (const auto& c : commands()) {
    const bool two = c.name.find(' ') != std::string::npos;
    if (two && args.size() >= 2 && c.name == args[0] + " " + args[1]) {
      found = &c;
      words = 2;
      break;
    }
    if (!two && c.name == args[0] && !found) {
      found = &c;
      words = 1;
    }
  }
  if (!found) {
    std::fprintf(stderr, "doorgeom: unknown command '%s' (see doorgeom --help)\n", args[0].c_str());
    return 2;
  }
  try {
    return found->run(
        std::vector<std::string>(args.begin() + static_cast<std::ptrdiff_t>(words), args.end()));
  } catch (const usage_error& e) {
    std::fprintf(stderr, "doorgeom: %s\n", e.what.c_str());
    return 2;
  } catch (const io_error& e) {  // an output that cannot be written: nothing is left behind
    std::fprintf(stderr, "doorgeom: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "doorgeom: error: %s\n", e.what());
    return 1;
  }
}
