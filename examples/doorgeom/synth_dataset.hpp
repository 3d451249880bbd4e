// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The input checks of the eval commands that score a doorgeom-synth dataset (`eval rgbd`,
// `eval hallway`, `eval teach`): DIR/dataset.json must be a doorgeom-synth-dataset/1 index of
// one of the presets the command scores, listing its frames as strings (as many as its "count"),
// and every file a frame needs must be there. Each check throws usage_error (exit status 2, one
// line naming the file or the preset) before any frame is read.

#include <cstdint>
#include <string>
#include <vector>

#include <sys/stat.h>

#include "cli.hpp"
#include "json.hpp"

namespace doorgeom::tool {

struct synth_dataset {
  std::string dir, index_path, preset;
  json index;
  std::vector<std::string> frames;  ///< frame names ("000004"), in the index's order
};

inline bool is_regular_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

/// DIR/dataset.json, checked. `command` ("eval rgbd") and `accepted` (the presets it scores)
/// make the message of a set of another preset.
inline synth_dataset read_synth_dataset(const std::string& dir, const std::string& command,
                                        const std::vector<std::string>& accepted) {
  synth_dataset d;
  d.dir = dir;
  d.index_path = dir + "/dataset.json";
  if (!is_regular_file(d.index_path))
    throw usage_error{dir + ": not a doorgeom-synth dataset (cannot read dataset.json)"};
  d.index = read_json_file(d.index_path);
  const auto frames = d.index.is_object() ? d.index.find("frames") : d.index.end();
  const auto schema = d.index.is_object() ? d.index.find("schema") : d.index.end();
  if (!d.index.is_object() || schema == d.index.end() || *schema != "doorgeom-synth-dataset/1" ||
      frames == d.index.end() || !frames->is_array())
    throw usage_error{d.index_path + ": not a doorgeom-synth-dataset/1 file"};
  const auto p = d.index.find("preset");
  d.preset = p != d.index.end() && p->is_string() ? p->get<std::string>() : "";
  bool ok = false;
  std::string names;
  for (const std::string& a : accepted) {
    ok = ok || d.preset == a;
    names += (names.empty() ? "" : " or ") + a;
  }
  if (!ok)
    throw usage_error{dir + ": a doorgeom-synth set of preset '" + d.preset + "'; " + command +
                      " scores " + names + " sets"};
  for (const auto& f : *frames) {
    if (!f.is_string()) throw usage_error{d.index_path + ": frames must be strings"};
    d.frames.push_back(f.get<std::string>());
  }
  if (const auto c = d.index.find("count");
      c != d.index.end() && c->is_number_unsigned() && c->get<std::uint64_t>() != d.frames.size())
    throw usage_error{d.index_path + ": count " + c->dump() + " but " +
                      std::to_string(d.frames.size()) + " frames listed"};
  return d;
}

/// The path of frame `name`'s file with the first of `suffixes` that exists ("_depth.pfm",
/// "_depth.png": the first preferred); usage_error naming the first when none does.
inline std::string frame_file(const synth_dataset& d, const std::string& name,
                              const std::vector<std::string>& suffixes) {
  const std::string base = d.dir + "/" + name;
  for (const std::string& s : suffixes)
    if (is_regular_file(base + s)) return base + s;
  std::string others;
  for (std::size_t k = 1; k < suffixes.size(); ++k)
    others += (others.empty() ? " (and no " : ", no ") + suffixes[k];
  if (!others.empty()) others += ")";
  throw usage_error{base + suffixes.front() + ": no such file" + others + " (listed in " +
                    d.index_path + ")"};
}

}  // namespace doorgeom::tool
