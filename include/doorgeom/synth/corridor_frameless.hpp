// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// `corridor_frameless`: corridor_door_views with frameless doors, some of them glazed.
///
/// corridor_lines (and so corridor_door_views) gives every door a frame: jamb linings and
/// casings standing proud of the wall. Real corridors also have frameless doors (a leaf hung in a
/// bare opening, flush doors with concealed frames) and glazed leaves, and the line-door
/// detector's frameless-glazed rule (detect/line_door_detector.hpp: no casing edge beside the
/// head AND a window inside) is aimed at exactly the combination such a door shows. This preset
/// measures what the rule costs on them.
///
/// Scene: corridor_lines' corridor of the same seed and index, with each door made frameless with
/// probability `frameless_options::share` (default 0.5; door_spec::has_frame = false: no linings,
/// no casings, the opening's reveal edges only, the skirting stopping at the opening). A frameless
/// leaf gets a glazing panel with probability `glazed` (0.5; glazing_panel in presets.hpp: a
/// vision panel in the upper half, a narrow latch-side strip, a fully glazed leaf or the upper
/// half glazed, equally likely) and otherwise none, and is flush with the wall with probability
/// `flush` (0.5; else recessed 0 ... 0.05 m). These draws come from a generator of their own, so
/// the corridor, the doors' places, sizes, colours and opening angles, the framed doors and the
/// distractors are corridor_lines' own (a framed door keeps corridor_lines' 20 % chance of the
/// upper vision panel). Camera: corridor_door_views' (aimed at a closed side-wall door, picked
/// among all of them, framed or not), 640x480 (even index) and 640x320 (odd). With share = 0 the
/// shot is corridor_door_views' but for its name.

#include <cstdint>

#include "doorgeom/synth/corridor_views.hpp"
#include "doorgeom/synth/presets.hpp"

namespace doorgeom::synth::presets {

/// corridor_frameless' default options: half the doors frameless, half of those glazed, half of
/// those flush.
inline frameless_options corridor_frameless_defaults() {
  return {0.5, 0.5, 0.5};
}

/// corridor_door_views with frameless, partly glazed doors (file comment).
inline shot corridor_frameless(std::uint64_t seed, std::size_t index,
                               const frameless_options& o = corridor_frameless_defaults()) {
  shot sh = detail::corridor_lines_shot(seed, index, "corridor_frameless", o);
  detail::aim_at_closed_door(sh, seed, index);
  return sh;
}

}  // namespace doorgeom::synth::presets
