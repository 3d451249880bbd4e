// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Output discipline of doorgeom's tools: every file is written under a temporary name in its
// target directory and renamed into place only when the whole command has succeeded, so a command
// that fails leaves nothing half-written.
//
//   tool::output_file json(out_path);           // nothing visible yet
//   json.write(text);                           // or write_png_rgb8(json.temp_path(), ...)
//   ...                                         // every other output likewise
//   json.commit();                              // rename; throws tool::io_error on failure
//
// An output_file that is destroyed uncommitted removes its temporary file. A target that exists
// and is not a regular file (a device such as /dev/stdout or /dev/full, a FIFO) is written in
// place, with the same checks; a directory is an error.

#include <stdexcept>
#include <string>

namespace doorgeom::tool {

/// A file the tool could not write (exit status 2: "cannot write PATH: reason").
struct io_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class output_file {
 public:
  /// Reserves `path`; the data goes to `<dir>/.<name>.tmp<pid>` until commit().
  explicit output_file(std::string path);
  output_file(const output_file&) = delete;
  output_file& operator=(const output_file&) = delete;
  output_file(output_file&& other) noexcept;
  output_file& operator=(output_file&&) = delete;
  ~output_file();

  const std::string& path() const noexcept { return path_; }
  /// Where writers that take a path (stb, PCD) put the data before commit().
  const std::string& temp_path() const noexcept { return temp_; }

  /// Writes `data` to the temporary file, checking every write and the close; throws io_error.
  void write(const std::string& data);
  /// Renames the temporary file to path(); throws io_error (and removes it) on failure.
  void commit();

 private:
  std::string path_;
  std::string temp_;
  bool committed_ = false;
  bool direct_ = false;  ///< the target is a device or pipe: written in place
};

/// Writes `data` to standard output, checking the write and the flush; throws io_error.
void write_stdout(const std::string& data);

/// write + commit in one step, for a command with a single output.
void write_file_atomically(const std::string& path, const std::string& data);

}  // namespace doorgeom::tool
