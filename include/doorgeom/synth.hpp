// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The synthetic scene generator in one include (CMake target doorgeom::synth; not part of the
/// umbrella <doorgeom/doorgeom.hpp>): scene model and builders (synth/scene.hpp), sensor models
/// (synth/sensors.hpp), the ray-cast renderer with ground truth (synth/render.hpp), presets and
/// sequences (synth/presets.hpp, synth/corridor_views.hpp, synth/corridor_frameless.hpp, all listed
/// in synth/registry.hpp) and detection scoring against the truth (synth/score_doors.hpp).
///
/// \code
/// #include <doorgeom/synth.hpp>
/// auto f = doorgeom::synth::render(doorgeom::synth::presets::door_leaf_3d(/*seed*/ 1, 0));
/// // f.depth (structured light), f.cloud (organized), f.truth.doors[0].T_camera_leaf ...
/// \endcode

#include "doorgeom/synth/corridor_frameless.hpp"
#include "doorgeom/synth/corridor_views.hpp"
#include "doorgeom/synth/presets.hpp"
#include "doorgeom/synth/registry.hpp"
#include "doorgeom/synth/render.hpp"
#include "doorgeom/synth/scene.hpp"
#include "doorgeom/synth/score_doors.hpp"
#include "doorgeom/synth/sensors.hpp"
