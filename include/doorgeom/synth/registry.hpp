// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The preset registry: every preset of the generator by name, the one list that tools and tests
/// read (presets.hpp, corridor_views.hpp, corridor_frameless.hpp define them).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/synth/corridor_frameless.hpp"
#include "doorgeom/synth/corridor_views.hpp"
#include "doorgeom/synth/presets.hpp"

namespace doorgeom::synth::presets {

/// One registered preset: its name, the function that makes shot `index` for a seed, how many
/// frames one sequence has (1 for single-frame presets), and the preset it varies (nullptr for
/// the papers' own presets).
struct preset_entry {
  const char* name;
  shot (*make)(std::uint64_t seed, std::size_t index);
  std::size_t frames_per_sequence;
  const char* variant_of;
};

/// Every preset, in the order the papers are listed (the five papers' presets, then the
/// approach sequence, then the variants: the line-door detector's evaluation sets and the
/// hallway sweep's cases, the demonstration with its demonstrator).
inline const std::vector<preset_entry>& registry() {
  static const std::vector<preset_entry> r{
      {"corridor_lines", &corridor_lines, 1, nullptr},
      {"open_doors_rgbd", &open_doors_rgbd, 1, nullptr},
      {"door_leaf_3d", &door_leaf_3d, 1, nullptr},
      {"hallway_sweep", &hallway_sweep, hallway_sweep_frames, nullptr},
      {"demonstration", &demonstration, demonstration_frames, nullptr},
      {"approach", &approach, approach_frames, nullptr},
      {"corridor_door_views", &corridor_door_views, 1, "corridor_lines"},
      {"corridor_frameless",
       [](std::uint64_t seed, std::size_t index) { return corridor_frameless(seed, index); }, 1,
       "corridor_lines"},
      {"hallway_cases", &hallway_cases, hallway_sweep_frames, "hallway_sweep"},
      {"demonstration_people", &demonstration_people, demonstration_frames, "demonstration"},
  };
  return r;
}

/// Names of all presets, in registry order.
inline const std::vector<std::string>& names() {
  static const std::vector<std::string> n = [] {
    std::vector<std::string> v;
    for (const auto& e : registry()) v.emplace_back(e.name);
    return v;
  }();
  return n;
}

/// The registry entry of `name`, or nullptr.
inline const preset_entry* find(const std::string& name) {
  for (const auto& e : registry())
    if (name == e.name) return &e;
  return nullptr;
}

/// A preset's shot by name; throws doorgeom::invalid_argument for an unknown name.
inline shot make(const std::string& name, std::uint64_t seed, std::size_t index) {
  const preset_entry* e = find(name);
  DOORGEOM_CHECK(e != nullptr, "presets::make: name must be one of presets::names()");
  return e->make(seed, index);
}

}  // namespace doorgeom::synth::presets
