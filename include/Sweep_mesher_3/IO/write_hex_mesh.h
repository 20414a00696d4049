// SPDX-License-Identifier: GPL-3.0-or-later
// One entry point for every hexahedral mesh format, chosen by the file's extension:
// .vtu (VTK XML), .vtk (legacy VTK), .msh (Gmsh 4.1, binary unless asked), .mesh (Medit),
// .inp (Abaqus, CalculiX) and, with the target Sweep_mesher_3::Exodus, .exo and .e (Exodus II).
#ifndef SWEEP_MESHER_3_IO_WRITE_HEX_MESH_H
#define SWEEP_MESHER_3_IO_WRITE_HEX_MESH_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/IO/Mesh_arrays.h>
#include <Sweep_mesher_3/IO/write_abaqus.h>
#include <Sweep_mesher_3/IO/write_medit.h>
#include <Sweep_mesher_3/IO/write_msh.h>
#include <Sweep_mesher_3/IO/write_vtk.h>
#include <Sweep_mesher_3/IO/write_vtu.h>

// Sweep_mesher_3::Exodus defines SWEEP_MESHER_3_WITH_EXODUS: the core needs no Exodus library.
#ifdef SWEEP_MESHER_3_WITH_EXODUS
#include <Sweep_mesher_3/IO/write_exodus.h>
#endif

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace Sweep_mesher_3 {
namespace internal {

[[noreturn]] inline void unknown_extension(const std::string& path, const char* supported) {
  const std::string extension = lower_case_extension(path);
  throw Sweep_error(Error_code::invalid_argument,
                    "cannot write '" + path + "': " +
                        (extension.empty() ? std::string("no file extension")
                                           : "unknown extension '" + extension + "'") +
                        "; supported: " + supported);
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` (and `cell_data`, e.g. {"scaled_jacobian", values}) in the format its
/// extension names, case-insensitively: .vtu (write_vtu()), .vtk (write_vtk()), .msh
/// (write_msh(), binary unless `encoding` says ASCII), .mesh (write_medit()), .inp
/// (write_abaqus()) and, with the CMake target Sweep_mesher_3::Exodus, .exo and .e
/// (write_exodus()). With its boundary groups (the VTK formats put them in a second file,
/// boundary_file_path(path)). Medit has no slot for cell data: there only levels and volumes
/// survive; Abaqus gets C3D8 elements and no data (write_abaqus() chooses the element type).
/// The file is written to a temporary and renamed when complete.
/// \throws Sweep_error (`Error_code::invalid_argument`) on an unknown extension or .exo without
/// the Exodus library, and as the format's writer does.
template <class Point>
void write_hex_mesh(const std::string& path, const Hex_mesh<Point>& mesh,
                    const Cell_data& cell_data = {}, Msh_encoding encoding = Msh_encoding::binary) {
  const std::string extension = internal::lower_case_extension(path);
#ifdef SWEEP_MESHER_3_WITH_EXODUS
  const bool exodus = extension == ".exo" || extension == ".e";
  const char* supported = ".vtu, .vtk, .msh, .mesh, .inp, .exo, .e";
#else
  if (extension == ".exo" || extension == ".e")
    throw Sweep_error(Error_code::invalid_argument,
                      "cannot write '" + path + "': Exodus II needs the Exodus library; link the target " +
                          "Sweep_mesher_3::Exodus (Debian: libexodusii-dev)");
  const bool exodus = false;
  const char* supported = ".vtu, .vtk, .msh, .mesh, .inp";
#endif
  if (extension != ".vtu" && extension != ".vtk" && extension != ".msh" && extension != ".mesh" &&
      extension != ".inp" && !exodus)
    internal::unknown_extension(path, supported);
  const internal::Mesh_arrays arrays = internal::hex_mesh_arrays(mesh, cell_data);
  if (extension == ".vtu") internal::write_vtu_arrays(path, arrays);
  else if (extension == ".vtk") internal::write_vtk_arrays(path, arrays);
  else if (extension == ".msh") internal::write_msh_arrays(path, arrays, encoding);
  else if (extension == ".mesh") internal::write_medit_arrays(path, arrays);
  else if (extension == ".inp") internal::write_abaqus_arrays(path, arrays, "");
#ifdef SWEEP_MESHER_3_WITH_EXODUS
  else internal::write_exodus_arrays(path, arrays);
#endif
}

/// \ingroup PkgSweepMesher3IO
/// Writes the quadratic hexes of `mesh` in the format its extension names, with its boundary
/// groups as quadratic quads (8 or 9 nodes): .vtu and .vtk (VTK cell types 25 and 29, the
/// groups in boundary_file_path(path) as types 23 and 28), .msh (Gmsh types 17 and 12 in
/// Gmsh's node order, gmsh_hex_node, the groups as types 16 and 10), .inp (20-node hexes only:
/// C3D20, or `abaqus_element_type` such as C3D20R; the groups' node sets hold every node of
/// their faces) and, with the Exodus target, .exo and .e (HEX20, HEX27 in exodus_hex_node's
/// order). Point data "half_level", cell data "layer", "volume" and `cell_data`. Medit's
/// .mesh is refused: its quadratic hexahedra are not written here.
/// \throws Sweep_error (`Error_code::invalid_argument`) on .mesh, on .inp with 27 nodes, on an
/// unknown extension or .exo without the Exodus library, before a file is opened; and as the
/// format's writer does.
template <class Point>
void write_hex_mesh(const std::string& path, const Quadratic_hex_mesh<Point>& mesh, const Cell_data& cell_data = {},
                    Msh_encoding encoding = Msh_encoding::binary, const std::string& abaqus_element_type = "") {
  const std::string extension = internal::lower_case_extension(path);
#ifdef SWEEP_MESHER_3_WITH_EXODUS
  const bool exodus = extension == ".exo" || extension == ".e";
  const char* supported = ".vtu, .vtk, .msh, .inp, .exo, .e";
#else
  if (extension == ".exo" || extension == ".e")
    throw Sweep_error(Error_code::invalid_argument,
                      "cannot write '" + path + "': Exodus II needs the Exodus library; link the target " +
                          "Sweep_mesher_3::Exodus (Debian: libexodusii-dev)");
  const bool exodus = false;
  const char* supported = ".vtu, .vtk, .msh, .inp";
#endif
  if (extension == ".mesh")
    throw Sweep_error(Error_code::invalid_argument,
                      "cannot write '" + path + "': quadratic hexahedra are not written as Medit .mesh; write " + supported);
  if (extension != ".vtu" && extension != ".vtk" && extension != ".msh" && extension != ".inp" && !exodus)
    internal::unknown_extension(path, supported);
  if (extension == ".inp" && mesh.nodes_per_hex != 20)
    throw Sweep_error(Error_code::invalid_argument,
                      "cannot write '" + path + "': Abaqus and CalculiX take 20-node quadratic hexahedra (C3D20), not " +
                          std::to_string(mesh.nodes_per_hex) + "-node ones");
  const internal::Mesh_arrays arrays = internal::quadratic_hex_mesh_arrays(mesh, cell_data);
  if (extension == ".vtu") internal::write_vtu_arrays(path, arrays);
  else if (extension == ".vtk") internal::write_vtk_arrays(path, arrays);
  else if (extension == ".msh") internal::write_msh_arrays(path, arrays, encoding);
  else if (extension == ".inp") internal::write_abaqus_arrays(path, arrays, abaqus_element_type);
#ifdef SWEEP_MESHER_3_WITH_EXODUS
  else internal::write_exodus_arrays(path, arrays);
#endif
}

} // namespace Sweep_mesher_3

#endif
