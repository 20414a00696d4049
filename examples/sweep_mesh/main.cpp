// SPDX-License-Identifier: GPL-3.0-or-later
// sweep_mesh: meshes a sweep volume with hexahedra, writes the mesh in the format its
// extension names and prints (and optionally writes as JSON) the quality report.
#include "Builtin_cases.h"
#include "input.h"
#include "options.h"
#include "quality_gate.h"
#include "report.h"
#include "writers.h"

#include <Sweep_mesher_3/Sweep_error.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>

namespace {

using namespace Sweep_mesher_3;
using namespace Sweep_mesher_3::tool;

int run(int argc, char** argv) {
  Options o;
  switch (parse_command_line(argc, argv, o)) {
  case Request::help: std::cout << usage; return 0;
  case Request::list_cases:
    for (const auto& name : builtin_case_names()) std::cout << name << "\n";
    return 0;
  case Request::mesh: break;
  }
  // A report that cannot be written is told before meshing, not after the mesh was written.
  if (!o.report.empty()) {
    const auto directory = std::filesystem::absolute(o.report).parent_path();
    std::error_code ignored;
    if (!std::filesystem::is_directory(directory, ignored))
      throw Sweep_error(Error_code::io_error, "cannot write the report '" + o.report + "': no directory '" +
                                                  directory.string() + "'");
    if (std::filesystem::is_directory(o.report, ignored))
      throw Sweep_error(Error_code::io_error, "cannot write the report '" + o.report + "': is a directory");
  }
  // A progress line on a terminal only: logs and pipes get the report alone.
  const bool show_progress = !o.quiet && ::isatty(STDERR_FILENO);
  const auto progress = [&](const std::string& step, double fraction) {
    if (show_progress) std::fprintf(stderr, "\r%-14s %3.0f%%", step.c_str(), 100 * fraction), std::fflush(stderr);
  };
  Meshed meshed = mesh_input(o, progress);
  if (show_progress) std::fprintf(stderr, "\r%-20s\r", "");

  const Gate_result gate = quality_gate(meshed, o.min_scaled_jacobian, o.max_deviation);
  if (!o.quiet) print_report(std::cout, meshed, o.verbose);
  // The report, when asked for, is written last and says whether the mesh was written and why not.
  const auto report = [&](const std::string& not_written) {
    if (!o.report.empty()) write_json_report(o.report, meshed, o.method, gate.passes, not_written);
  };
  if (!gate.passes) {
    print_gate_failure(std::cerr, meshed, gate, o.min_scaled_jacobian, o.max_deviation);
    if (!o.keep_invalid) {
      if (!o.output.empty()) std::cerr << "sweep_mesh: " << o.output << " not written (--keep-invalid writes it anyway)\n";
      report(o.output.empty() ? "no output asked for (-o)" : "the mesh fails the quality gate");
      return 1;
    }
  }
  try {
    write_outputs(o, meshed, scaled_jacobians_of(meshed, gate));
  } catch (const Sweep_error& e) {
    report(std::string("write error: ") + e.what());
    throw;
  }
  report(o.output.empty() ? "no output asked for (-o)" : "");
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const Sweep_error& e) {
    std::cerr << "sweep_mesh: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "sweep_mesh: error: out of memory: the mesh asked for does not fit in this machine's memory "
                 "(fewer layers or a coarser element size make it smaller)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sweep_mesh: internal error: " << e.what() << "\n";
    return 3;
  }
}
