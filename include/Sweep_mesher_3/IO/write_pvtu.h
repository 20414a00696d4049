// SPDX-License-Identifier: GPL-3.0-or-later
// Partitioned VTK XML output for distributed solvers and ParaView: a .pvtu naming N .vtu
// pieces, the hexes split by volume and layer ranges, each piece with the global node and hex
// numbers and, per node, the piece that owns it and whether other pieces share it.
#ifndef SWEEP_MESHER_3_IO_WRITE_PVTU_H
#define SWEEP_MESHER_3_IO_WRITE_PVTU_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/IO/Mesh_arrays.h>
#include <Sweep_mesher_3/IO/write_vtu.h>
#include <Sweep_mesher_3/internal/atomic_file.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3IO
/// The path of piece `part` of a partitioned mesh written to `path`: mesh.pvtu -> mesh_p<part>.vtu.
inline std::string piece_file_path(const std::string& path, std::size_t part) {
  return path.substr(0, internal::extension_start(path)) + "_p" + std::to_string(part) + ".vtu";
}

namespace internal {

// The hexes of each of `parts` pieces: the hexes ordered by volume then layer (stably), cut
// between layers so that each piece holds about the same number of hexes.
template <class Point>
std::vector<std::vector<std::uint32_t>> pieces_by_layer_ranges(const Hex_mesh<Point>& mesh, std::size_t parts) {
  const std::size_t m = mesh.hexes.size();
  const auto volume = [&](std::size_t h) { return mesh.hex_volume.empty() ? 0 : mesh.hex_volume[h]; };
  const auto layer = [&](std::size_t h) { return mesh.hex_layer.empty() ? 0 : mesh.hex_layer[h]; };
  std::vector<std::uint32_t> order(m);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::make_pair(volume(a), layer(a)) < std::make_pair(volume(b), layer(b));
  });
  std::vector<std::size_t> slab_start;  // runs of one volume and layer in `order`
  for (std::size_t i = 0; i < m; ++i)
    if (i == 0 || volume(order[i]) != volume(order[i - 1]) || layer(order[i]) != layer(order[i - 1]))
      slab_start.push_back(i);
  const std::size_t slabs = slab_start.size();
  slab_start.push_back(m);
  if (parts < 1 || parts > slabs)
    throw Sweep_error(Error_code::invalid_argument,
                      "cannot split the mesh into " + std::to_string(parts) + " pieces: it has " + std::to_string(slabs) +
                          " layers (counted per volume), and a piece holds whole layers");
  std::vector<std::vector<std::uint32_t>> pieces(parts);
  std::size_t slab = 0;
  for (std::size_t p = 0; p < parts; ++p) {
    // Whole slabs until the piece reaches its share of the hexes, leaving one for each piece after it.
    do {
      pieces[p].insert(pieces[p].end(), order.begin() + std::ptrdiff_t(slab_start[slab]),
                       order.begin() + std::ptrdiff_t(slab_start[slab + 1]));
      ++slab;
    } while (slabs - slab > parts - p - 1 && (p + 1 == parts || slab_start[slab] < (p + 1) * m / parts));
  }
  return pieces;
}

} // namespace internal

/// \ingroup PkgSweepMesher3IO
/// Writes `mesh` to `path` (a .pvtu) as `parts` .vtu pieces beside it (piece_file_path()),
/// the hexes split by volume and whole layers into pieces of about equal size. Each piece holds
/// its hexes and the nodes they use, with point data "level" (when present), "global_node_id"
/// (the node's index in `mesh`), "owner_part" (the lowest piece that holds the node) and
/// "shared" (1 when another piece holds it too), and cell data "layer", "volume" (those present),
/// "global_hex_id" and `cell_data`. The boundary groups go, for the whole mesh, to
/// boundary_file_path(path) as write_vtu() writes them. Every file appears only once all are complete.
/// \throws Sweep_error as write_vtu() does, and `Error_code::invalid_argument` when `parts` is 0
/// or exceeds the mesh's layers (counted per volume).
template <class Point>
void write_pvtu(const std::string& path, const Hex_mesh<Point>& mesh, std::size_t parts, const Cell_data& cell_data = {}) {
  using namespace internal;
  const Mesh_arrays whole = hex_mesh_arrays(mesh, cell_data);  // checks everything first
  const auto pieces = pieces_by_layer_ranges(mesh, parts);
  const std::size_t n = mesh.points.size();
  std::vector<std::int32_t> owner(n, -1), last(n, -1);
  for (std::size_t p = 0; p < parts; ++p)
    for (std::uint32_t h : pieces[p])
      for (std::uint32_t v : mesh.hexes[h]) {
        if (owner[v] < 0) owner[v] = std::int32_t(p);
        last[v] = std::int32_t(p);
      }

  std::vector<std::unique_ptr<Atomic_file>> files;
  std::array<std::vector<std::string>, 3> declared;  // the pieces' point, cell Int32 and cell Float64 arrays
  for (std::size_t p = 0; p < parts; ++p) {
    const std::vector<std::uint32_t>& hexes = pieces[p];
    std::vector<std::uint32_t> nodes;
    for (std::uint32_t h : hexes) nodes.insert(nodes.end(), mesh.hexes[h].begin(), mesh.hexes[h].end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    const auto local = [&](std::uint32_t v) {
      return std::uint32_t(std::lower_bound(nodes.begin(), nodes.end(), v) - nodes.begin());
    };
    std::vector<std::uint32_t> connectivity;
    connectivity.reserve(8 * hexes.size());
    for (std::uint32_t h : hexes)
      for (std::uint32_t v : mesh.hexes[h]) connectivity.push_back(local(v));
    std::vector<std::int32_t> level, global_node, node_owner, shared, layer, volume, global_hex;
    std::vector<std::vector<double>> doubles(whole.cell_doubles.size());
    for (std::uint32_t v : nodes) {
      if (!mesh.node_level.empty()) level.push_back(mesh.node_level[v]);
      global_node.push_back(std::int32_t(v));
      node_owner.push_back(owner[v]);
      shared.push_back(owner[v] != last[v] ? 1 : 0);
    }
    for (std::uint32_t h : hexes) {
      if (!mesh.hex_layer.empty()) layer.push_back(mesh.hex_layer[h]);
      if (!mesh.hex_volume.empty()) volume.push_back(mesh.hex_volume[h]);
      global_hex.push_back(std::int32_t(h));
      for (std::size_t a = 0; a < doubles.size(); ++a) doubles[a].push_back(whole.cell_doubles[a].values[h]);
    }
    Mesh_arrays piece;
    for (std::uint32_t v : nodes) piece.xyz.insert(piece.xyz.end(), &whole.xyz[3 * std::size_t(v)], &whole.xyz[3 * std::size_t(v)] + 3);
    piece.number_of_points = nodes.size();
    piece.connectivity = connectivity.data();
    piece.number_of_cells = hexes.size();
    if (!level.empty()) piece.point_ints.push_back({"level", level.data()});
    piece.point_ints.push_back({"global_node_id", global_node.data()});
    piece.point_ints.push_back({"owner_part", node_owner.data()});
    piece.point_ints.push_back({"shared", shared.data()});
    if (!layer.empty()) piece.cell_ints.push_back({"layer", layer.data()});
    if (!volume.empty()) piece.cell_ints.push_back({"volume", volume.data()});
    piece.cell_ints.push_back({"global_hex_id", global_hex.data()});
    for (std::size_t a = 0; a < doubles.size(); ++a) piece.cell_doubles.push_back({whole.cell_doubles[a].name, doubles[a].data()});
    files.push_back(std::make_unique<Atomic_file>(piece_file_path(path, p)));
    fill_vtu(*files.back(), piece);
    if (p == 0) declared = {array_names(piece.point_ints), array_names(piece.cell_ints), array_names(piece.cell_doubles)};
  }
  if (whole.groups.size() > 0) {
    const Boundary_surface surface(whole);
    files.push_back(std::make_unique<Atomic_file>(boundary_file_path(path)));
    fill_vtu(*files.back(), surface.arrays());
  }
  // The .pvtu: the arrays every piece has, and the pieces by their names beside it.
  auto index = std::make_unique<Atomic_file>(path);
  Atomic_file& out = *index;
  out.write("<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"");
  out.write(host_is_little_endian() ? "LittleEndian" : "BigEndian");
  out.write("\" header_type=\"UInt64\">\n  <PUnstructuredGrid GhostLevel=\"0\">\n    <PPointData>\n");
  const auto array = [&](const char* type, const std::string& name) {
    out.write("      <PDataArray type=\"");
    out.write(type);
    out.write("\" Name=\"");
    out.write(name);
    out.write("\"/>\n");
  };
  for (const auto& name : declared[0]) array("Int32", name);
  out.write("    </PPointData>\n    <PCellData>\n");
  for (const auto& name : declared[1]) array("Int32", name);
  for (const auto& name : declared[2]) array("Float64", name);
  out.write("    </PCellData>\n    <PPoints>\n      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n"
            "    </PPoints>\n");
  for (std::size_t p = 0; p < parts; ++p) {
    out.write("    <Piece Source=\"");
    out.write(std::filesystem::path(piece_file_path(path, p)).filename().string());
    out.write("\"/>\n");
  }
  out.write("  </PUnstructuredGrid>\n</VTKFile>\n");
  files.push_back(std::move(index));
  for (auto& file : files) file->commit();
}

} // namespace Sweep_mesher_3

#endif
