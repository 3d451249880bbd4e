// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include <doorgeom/version.hpp>

#include "cli.hpp"
#include "json.hpp"
#include "output_file.hpp"

namespace doorgeom::tool {
std::vector<command>& commands() {
  static std::vector<command> list;
  return list;
}
}  // namespace doorgeom::tool

namespace {
/// Lists the commands whose name starts with `group` ("" = all of them) on stdout.
void print_help(const std::string& group = "") {
  auto cmds = doorgeom::tool::commands();
  std::sort(cmds.begin(), cmds.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  if (group.empty())
    std::printf("doorgeom %s: door-detection geometry\n\nusage:\n", DOORGEOM_VERSION_STRING);
  else
    std::printf("doorgeom %s: one of\n", group.c_str());
  for (const auto& c : cmds)
    if (group.empty() || c.name.rfind(group + " ", 0) == 0)
      std::printf("  doorgeom %s %s\n      %s\n", c.name.c_str(), c.usage.c_str(),
                  c.summary.c_str());
  std::printf("\n'doorgeom COMMAND --help' describes a command and all its options.\n");
}

/// True when `word` is the first of a two-word command ("detect", "eval", "fit").
bool is_group(const std::string& word) {
  for (const auto& c : doorgeom::tool::commands())
    if (c.name.rfind(word + " ", 0) == 0) return true;
  return false;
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
  if (!found && is_group(args[0])) {
    // `doorgeom detect` (or `doorgeom detect --help`) lists the detect commands.
    if (args.size() == 1 || args[1] == "--help" || args[1] == "-h") {
      print_help(args[0]);
      return 0;
    }
    std::fprintf(stderr, "doorgeom: unknown command '%s %s' (see doorgeom %s --help)\n",
                 args[0].c_str(), args[1].c_str(), args[0].c_str());
    return 2;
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
  } catch (const json_error& e) {  // an unreadable or malformed JSON input, named in the message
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
