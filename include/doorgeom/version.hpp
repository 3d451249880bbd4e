// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Library version (kept equal to the CMake project version).

#define DOORGEOM_VERSION_MAJOR 0
#define DOORGEOM_VERSION_MINOR 1
#define DOORGEOM_VERSION_PATCH 0
#define DOORGEOM_VERSION_STRING "0.1.0"
