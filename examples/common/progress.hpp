// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A progress line for the tools' long runs (doorgeom eval ..., doorgeom-synth).

#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>

#include <unistd.h>

namespace doorgeom::tool {

/// A progress line on stderr for commands that run over many frames: shown when stderr is a
/// terminal (rewritten in place) or when asked for (`--progress`; then one line per tenth of the
/// run when stderr is not a terminal). Nothing is printed otherwise.
class progress_line {
 public:
  /// `command`: a doorgeom subcommand ("eval lines": lines read "doorgeom eval lines: ...") or
  /// another program's name ("doorgeom-synth").
  progress_line(std::string command, bool asked)
      : command_(command.rfind("doorgeom-", 0) == 0 ? std::move(command)
                                                    : "doorgeom " + std::move(command)),
        tty_(::isatty(STDERR_FILENO) == 1),
        on_(asked || tty_) {}
  progress_line(const progress_line&) = delete;
  progress_line& operator=(const progress_line&) = delete;
  ~progress_line() { done(); }

  /// `done` of `total` items finished.
  void update(std::size_t done, std::size_t total) {
    if (!on_ || total == 0) return;
    const std::size_t tenth = done * 10 / total;
    if (tty_) {
      std::fprintf(stderr, "\r%s: %zu / %zu frames", command_.c_str(), done, total);
    } else if (tenth != last_tenth_ || done == total) {
      std::fprintf(stderr, "%s: %zu / %zu frames\n", command_.c_str(), done, total);
      last_tenth_ = tenth;
    }
    std::fflush(stderr);
    shown_ = true;
  }

  /// Ends the line (called before the command prints its results).
  void done() {
    if (on_ && tty_ && shown_) std::fputs("\r\033[K", stderr);
    shown_ = false;
  }

 private:
  std::string command_;
  bool tty_ = false, on_ = false, shown_ = false;
  std::size_t last_tenth_ = 0;
};

}  // namespace doorgeom::tool
