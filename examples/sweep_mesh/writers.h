// SPDX-License-Identifier: GPL-3.0-or-later
// sweep_mesh's output files: the hex mesh (with its scaled Jacobians) or one level's quads at
// -o, and with --level-surfaces every level's quads beside it.
#ifndef SWEEP_MESH_WRITERS_H
#define SWEEP_MESH_WRITERS_H

#include "input.h"

#include <vector>

namespace Sweep_mesher_3 {
namespace tool {

// Writes what the options ask for (nothing without -o) and, unless quiet, says so on stdout.
void write_outputs(const Options& options, Meshed& meshed, const std::vector<double>& scaled_jacobian);

} // namespace tool
} // namespace Sweep_mesher_3

#endif
