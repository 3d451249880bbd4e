// SPDX-License-Identifier: BSD-3-Clause
#include "output_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include <sys/stat.h>
#include <unistd.h>

namespace doorgeom::tool {

namespace {
std::string temp_name_for(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + name + ".tmp" + std::to_string(static_cast<long>(::getpid()));
}
[[noreturn]] void fail(const std::string& path, const char* what) {
  throw io_error("cannot write " + path + ": " + what);
}
}  // namespace

output_file::output_file(std::string path) : path_(std::move(path)), temp_(temp_name_for(path_)) {
  if (path_.empty() || path_.back() == '/') fail(path_, "not a file name");
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) fail(path_, "is a directory");
    // A device or pipe (/dev/stdout, /dev/full, a FIFO) is written in place: it cannot be
    // replaced by a rename, and must not be.
    if (!S_ISREG(st.st_mode)) {
      temp_ = path_;
      direct_ = true;
    }
  }
}

output_file::output_file(output_file&& other) noexcept
    : path_(std::move(other.path_)),
      temp_(std::move(other.temp_)),
      committed_(other.committed_),
      direct_(other.direct_) {
  other.committed_ = true;  // the moved-from object owns nothing
}

output_file::~output_file() {
  if (!committed_ && !direct_) std::remove(temp_.c_str());
}

void output_file::write(const std::string& data) {
  std::FILE* f = std::fopen(temp_.c_str(), "wb");
  if (!f) fail(path_, std::strerror(errno));
  const bool wrote = std::fwrite(data.data(), 1, data.size(), f) == data.size();
  const int saved = errno;
  const bool flushed = std::fflush(f) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!wrote || !flushed || !closed) {
    const int e = wrote ? errno : saved;
    if (!direct_) std::remove(temp_.c_str());
    fail(path_, std::strerror(e));
  }
}

void output_file::commit() {
  if (committed_) return;
  if (direct_) {
    committed_ = true;
    return;
  }
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int saved = errno;
    std::remove(temp_.c_str());
    committed_ = true;
    fail(path_, std::strerror(saved));
  }
  committed_ = true;
}

void write_stdout(const std::string& data) {
  const bool wrote = std::fwrite(data.data(), 1, data.size(), stdout) == data.size();
  const int saved = errno;
  if (!wrote || std::fflush(stdout) != 0)
    fail("standard output", std::strerror(wrote ? errno : saved));
}

void write_file_atomically(const std::string& path, const std::string& data) {
  output_file f(path);
  f.write(data);
  f.commit();
}

}  // namespace doorgeom::tool
