// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The synthetic scene generator in one include: scene model and builders (scene.hpp), sensor
/// models (sensors.hpp), ray-cast renderer with ground truth (render.hpp), presets and sequences
/// (presets.hpp).
///
/// \code
/// #include <doorgeom/synth/synth.hpp>
/// auto f = doorgeom::synth::render(doorgeom::synth::presets::door_leaf_3d(/*seed*/ 1, /*index*/
/// 0));
/// // f.depth (structured light), f.cloud (organized), f.truth.doors[0].T_camera_leaf ...
/// \endcode

#include "doorgeom/synth/presets.hpp"
#include "doorgeom/synth/render.hpp"
#include "doorgeom/synth/scene.hpp"
#include "doorgeom/synth/sensors.hpp"
