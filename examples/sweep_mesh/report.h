// SPDX-License-Identifier: GPL-3.0-or-later
// sweep_mesh's report: the library's quality report and what the tool knows besides (the case,
// the linking sides, the corrections), as JSON (--report) and as text on stdout.
#ifndef SWEEP_MESH_REPORT_H
#define SWEEP_MESH_REPORT_H

#include "input.h"

#include <ostream>
#include <string>

namespace Sweep_mesher_3 {
namespace tool {

// Written to a temporary and renamed: nothing half-written on failure. `not_written`: why the
// mesh was not written (empty: it was). Fields of a step the method did not run are left out.
void write_json_report(const std::string& path, const Meshed& meshed, Sweep_method method, bool passes_quality_gate,
                       const std::string& not_written);

// `verbose`: also the time of each step and the quality per layer.
void print_report(std::ostream& out, const Meshed& meshed, bool verbose);

} // namespace tool
} // namespace Sweep_mesher_3

#endif
