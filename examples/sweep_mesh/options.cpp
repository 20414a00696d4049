// SPDX-License-Identifier: GPL-3.0-or-later
// Parsing sweep_mesh's command line (options.h).
#include "options.h"

#include "Builtin_cases.h"

#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/Sweep_error.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

namespace Sweep_mesher_3 {
namespace tool {

const char* const usage =
    "usage: sweep_mesh [--case NAME | CASE.json | PART.step | PART.stl\n"
    "                   | --source-cap S.off --target-cap T.off --layers N]\n"
    "                  [-o FILE] [options]\n"
    "Meshes a sweep volume with hexahedra (Roca, Sarrate and Huerta's projection method).\n"
    "\n"
    "  --case NAME          the built-in case to mesh (default: twisted_squares)\n"
    "  --list-cases         print the built-in case names, one a line\n"
    "  CASE.json            a case file (doc/case_file.md): one sweep volume, or an assembly of\n"
    "                       volumes meshed conformally (\"volumes\"); the built-in cases are in cases/\n"
    "  PART.step, PART.stp, PART.brep, PART.brp\n"
    "                       a CAD file (doc/cad.md): each solid swept between the faces found\n"
    "                       for it, solids that share faces meshed conformally, one boundary\n"
    "                       group per B-rep face (face_<index in the file>)\n"
    "  PART.stl, PART.off, PART.ply, PART.obj\n"
    "                       a solid as a closed triangle mesh (doc/triangle_solids.md): cut into\n"
    "                       faces at sharp edges, swept as a CAD solid, one group per face\n"
    "  --feature-angle DEG  edges sharper than this bound the faces of a triangle-mesh solid\n"
    "                       (default 40)\n"
    "  --solid N            mesh solid N of the CAD file only (from 0, in the file's order)\n"
    "  --source-face N, --target-face N\n"
    "                       the caps to sweep between, by face index in the CAD file (or in\n"
    "                       the segmentation of a triangle-mesh solid)\n"
    "  --skip-unsweepable   report a CAD solid that cannot be swept and mesh the others (default:\n"
    "                       the run fails, naming each such solid and why)\n"
    "  --source-cap FILE    the source cap as a triangle mesh (.off, .stl, .ply, .obj), a disk\n"
    "                       with any holes; with --target-cap and --layers: the volume between\n"
    "                       the two caps, their loops joined by ruled sides\n"
    "  --target-cap FILE    the target cap as a triangle mesh\n"
    "  --layers N           the number of layers between the two caps (CAD: of every sweep)\n"
    "  --path FILE          a polyline from cap to cap, one \"x y z\" a line: the sides follow it\n"
    "  --element-size H     the boundary spacing and cap element size for triangle-mesh caps\n"
    "                       (default: the source cap's mean boundary edge) or a CAD file (in its\n"
    "                       length unit; default: a twentieth of the bounding-box diagonal)\n"
    "  --source-mesh FILE   a quad mesh of the source cap (OFF or STOFF with (u,v)) instead of\n"
    "                       the generated one; its boundary must pass through the cap's loop nodes\n"
    "  -o, --output FILE    write the hex mesh; the format follows the extension:\n"
    "                       .vtu (binary VTK XML), .vtk (legacy VTK), .msh (Gmsh 4.1), .mesh (Medit),\n"
    "                       .inp (Abaqus, CalculiX), .exo or .e (Exodus II); each with the named\n"
    "                       boundary groups (VTK: in FILE_boundary.vtu or .vtk beside it)\n"
    "  --order N            1: linear hexahedra (default); 2: quadratic hexahedra whose edge, face and\n"
    "                       cell nodes lie on the caps, the linking sides and the level maps (single\n"
    "                       volumes; .vtu, .vtk, .msh, .inp, .exo; the quality report samples the\n"
    "                       Jacobian at the corners and Gauss points)\n"
    "  --quadratic-nodes N  with --order 2: 20 (serendipity, default; .inp: C3D20) or 27 nodes a hex\n"
    "                       (not .inp: CalculiX has no 27-node brick)\n"
    "  --msh-ascii          write every .msh as ASCII instead of binary (gmshToFoam reads ASCII only)\n"
    "  --layer K            write only the quads of level K (0: source cap, r: target cap; a ring\n"
    "                       has levels 0 to r - 1) to -o\n"
    "  --level-surfaces     also write every level's quads, to FILE_level_K.EXT beside -o FILE\n"
    "  --report FILE.json   write the quality report as JSON\n"
    "  --min-scaled-jacobian X\n"
    "                       quality gate: fail (exit 1, no mesh written) when a hex has a scaled\n"
    "                       Jacobian <= X or is inverted (default 0), or when the mesh's boundary\n"
    "                       intersects itself (the volume overlaps itself)\n"
    "  --max-deviation F    quality gate: fail when a linking-side or cap face's centre lies farther\n"
    "                       than F times the face's size from the true surface (default 0.5)\n"
    "  --max-hexes N        refuse, before meshing, a mesh estimated above N hexahedra or above this\n"
    "                       machine's memory (default 50000000)\n"
    "  --keep-invalid       write the mesh even when it fails the quality gate\n"
    "  --parts N            with -o FILE.pvtu: write the mesh as N .vtu pieces of whole layers, with\n"
    "                       global node and hex numbers and the nodes pieces share marked\n"
    "  --stream             write the levels to -o as they are made, keeping only a few in memory\n"
    "                       (binary .msh or .vtu, one sweep volume; done by itself when the mesh\n"
    "                       would take more than half of this machine's memory)\n"
    "  --edge-nodes MODE    nodes on the linking sides' edges: follow (the edge mesher that follows\n"
    "                       the opposite edge, default), equidistant, parameter\n"
    "  --layer-fit FIT      the inner levels' maps: centred (default), knupp (the paper's eq.\n"
    "                       (18)-(24), default with --method paper) or normal_constrained\n"
    "  --blend WEIGHT       weight of eq. (26): level_ratio (k/r, default) or arc_length\n"
    "  --projection METHOD  target cap: least_squares_uv (eq. (15), default) or closest_point\n"
    "  --method METHOD      corrected (default: residual correction of the affine maps, smoothing of\n"
    "                       a folded target cap and of inverted hexes) or paper (the published\n"
    "                       method alone: eq. (14)-(15), (24)-(26), no correction, no smoothing)\n"
    "  --threads N          threads for the layers (0: all cores, default)\n"
    "  --quiet              print nothing but errors\n"
    "  --verbose            also print the time of each step and the per-layer quality\n"
    "  --help               this text\n";

void usage_error(const std::string& message) {
  throw Sweep_error(Error_code::invalid_argument, message + " (see sweep_mesh --help)");
}

namespace {

template <class Enum>
Enum parse_choice(const std::string& option, const std::string& value, const std::map<std::string, Enum>& choices) {
  const auto it = choices.find(value);
  if (it != choices.end()) return it->second;
  std::string known;
  for (const auto& [name, e] : choices) known += (known.empty() ? "" : ", ") + name;
  usage_error(option + ": unknown value '" + value + "'; expected one of " + known);
}

bool is_triangle_mesh_file(const std::string& path) {
  const std::string e = internal::lower_case_extension(path);
  return e == ".off" || e == ".stl" || e == ".ply" || e == ".obj";
}

bool is_cad_file(const std::string& path) {
  const std::string e = internal::lower_case_extension(path);
  return e == ".step" || e == ".stp" || e == ".brep" || e == ".brp";
}

std::size_t parse_index(const std::string& option, const std::string& v) {
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || n < 0) usage_error(option + ": expected an index from 0, got '" + v + "'");
  return std::size_t(n);
}

} // namespace

Request parse_command_line(int argc, char** argv, Options& o) {
  o.case_name = builtin_case_names().front();
  bool quadratic_nodes_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") return Request::help;
    else if (a == "--list-cases") return Request::list_cases;
    else if (a == "--case") o.case_name = value();
    else if (a == "--case-file") o.case_file = value();
    else if (a == "--source-cap") o.source_cap = value();
    else if (a == "--target-cap") o.target_cap = value();
    else if (a == "--path") o.path = value();
    else if (a == "--source-mesh") o.source_mesh = value();
    else if (a == "--layers") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 1 || n > 100000) usage_error("--layers: expected a count from 1 to 100000, got '" + v + "'");
      o.layers = int(n);
    } else if (a == "--element-size") {
      const std::string v = value();
      char* end = nullptr;
      o.element_size = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(o.element_size > 0) || !std::isfinite(o.element_size))
        usage_error("--element-size: expected a positive number, got '" + v + "'");
    } else if (a.size() > 5 && a.substr(a.size() - 5) == ".json" && a[0] != '-') o.case_file = a;
    else if (a[0] != '-' && is_cad_file(a)) {
      if (!o.cad_file.empty()) usage_error("two CAD files, '" + o.cad_file + "' and '" + a + "': give one");
      o.cad_file = a;
    } else if (a[0] != '-' && is_triangle_mesh_file(a)) {
      // A triangle mesh given alone (not after --source-cap or --target-cap) is a solid.
      if (!o.solid_file.empty()) usage_error("two triangle-mesh solids, '" + o.solid_file + "' and '" + a + "': give one");
      o.solid_file = a;
    } else if (a == "--feature-angle") {
      const std::string v = value();
      char* end = nullptr;
      const double angle = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(angle > 0 && angle < 180))
        usage_error("--feature-angle: expected degrees between 0 and 180, got '" + v + "'");
      o.feature_angle = angle;
    } else if (a == "--solid") o.solid = parse_index(a, value());
    else if (a == "--source-face") o.source_face = parse_index(a, value());
    else if (a == "--target-face") o.target_face = parse_index(a, value());
    else if (a == "--skip-unsweepable") o.skip_unsweepable = true;
    else if (a == "-o" || a == "--output") o.output = value();
    else if (a == "--report") o.report = value();
    else if (a == "--msh-ascii") o.msh_ascii = true;
    else if (a == "--quiet") o.quiet = true;
    else if (a == "--verbose") o.verbose = true;
    else if (a == "--level-surfaces") o.level_surfaces = true;
    else if (a == "--keep-invalid") o.keep_invalid = true;
    else if (a == "--stream") o.stream = true;
    else if (a == "--layer") {
      const std::string v = value();
      char* end = nullptr;
      const long k = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || k < 0) usage_error("--layer: expected a level number from 0, got '" + v + "'");
      o.layer = int(k);
    } else if (a == "--min-scaled-jacobian") {
      const std::string v = value();
      char* end = nullptr;
      o.min_scaled_jacobian = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(o.min_scaled_jacobian >= -1 && o.min_scaled_jacobian < 1))
        usage_error("--min-scaled-jacobian: expected a number in [-1, 1), got '" + v + "'");
    }
    else if (a == "--max-deviation") {
      const std::string v = value();
      char* end = nullptr;
      o.max_deviation = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(o.max_deviation > 0) || !std::isfinite(o.max_deviation))
        usage_error("--max-deviation: expected a positive number, got '" + v + "'");
    }
    else if (a == "--max-hexes") {
      const std::string v = value();
      char* end = nullptr;
      o.max_hexes = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(o.max_hexes >= 1) || !std::isfinite(o.max_hexes))
        usage_error("--max-hexes: expected a count of at least 1, got '" + v + "'");
    }
    else if (a == "--edge-nodes") {
      o.edge_nodes = parse_choice<Edge_nodes>(a, value(), {{"follow", Edge_nodes::follow}, {"equidistant", Edge_nodes::equidistant}, {"parameter", Edge_nodes::parameter}});
      o.edge_nodes_given = true;
    } else if (a == "--layer-fit")
      o.layer_fit = parse_choice<Layer_fit>(a, value(), {{"knupp", Layer_fit::knupp}, {"centred", Layer_fit::centred},
                                                        {"normal_constrained", Layer_fit::normal_constrained}});
    else if (a == "--blend")
      o.blend = parse_choice<Blend_weight>(a, value(), {{"level_ratio", Blend_weight::level_ratio}, {"arc_length", Blend_weight::arc_length}});
    else if (a == "--projection")
      o.projection = parse_choice<Cap_projection>(a, value(), {{"least_squares_uv", Cap_projection::least_squares_uv}, {"closest_point", Cap_projection::closest_point}});
    else if (a == "--method")
      o.method = parse_choice<Sweep_method>(a, value(), {{"corrected", Sweep_method::corrected}, {"paper", Sweep_method::paper}});
    else if (a == "--parts") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 1 || n > 100000) usage_error("--parts: expected a count from 1, got '" + v + "'");
      o.parts = std::size_t(n);
    } else if (a == "--order") {
      const std::string v = value();
      if (v != "1" && v != "2") usage_error("--order: expected 1 (linear) or 2 (quadratic hexahedra), got '" + v + "'");
      o.order = v == "1" ? 1 : 2;
    } else if (a == "--quadratic-nodes") {
      const std::string v = value();
      if (v != "20" && v != "27") usage_error("--quadratic-nodes: expected 20 or 27, got '" + v + "'");
      o.quadratic_nodes = v == "20" ? 20 : 27;
      quadratic_nodes_given = true;
    } else if (a == "--threads") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 0 || n > 1024) usage_error("--threads: expected a count from 0 to 1024, got '" + v + "'");
      o.threads = unsigned(n);
    } else if (const std::string e = internal::lower_case_extension(a);
               a[0] != '-' && std::any_of(e.begin(), e.end(), [](unsigned char c) { return std::isalpha(c) != 0; }))
      usage_error("'" + a + "': unknown input format '" + e +
                  "'; a solid is a closed triangle mesh (.stl, .off, .ply, .obj) or a CAD file (.step, .stp, .brep, .brp), "
                  "a case a .json file");
    else usage_error("unknown argument '" + a + "'");
  }
  if (quadratic_nodes_given && o.order != 2) usage_error("--quadratic-nodes goes with --order 2");
  if (o.order == 2 && (o.layer >= 0 || o.level_surfaces))
    usage_error("--layer and --level-surfaces write linear quads: they do not go with --order 2");
  namespace fs = std::filesystem;
  std::error_code ignored;
  if (!o.output.empty() && fs::is_directory(o.output, ignored))
    throw Sweep_error(Error_code::io_error, "cannot write '" + o.output + "': is a directory");
  if (!o.report.empty() && !o.output.empty() &&
      fs::weakly_canonical(o.report, ignored) == fs::weakly_canonical(o.output, ignored))
    usage_error("--report and -o name the same file '" + o.output + "'; the report would replace the mesh");
  // Fail on an unknown format before meshing, not after.
  if (!o.output.empty()) {
    const std::string extension = internal::lower_case_extension(o.output);
    const bool surface = o.layer >= 0;
#ifdef SWEEP_MESHER_3_WITH_EXODUS
    const bool volume_format = extension == ".inp" || extension == ".exo" || extension == ".e";
#else
    if (extension == ".exo" || extension == ".e")
      usage_error("this sweep_mesh was built without the Exodus II library (Debian: libexodusii-dev): it cannot write '" +
                  o.output + "'");
    const bool volume_format = extension == ".inp";
#endif
    if ((extension == ".pvtu") != (o.parts > 0))
      usage_error(o.parts > 0 ? "--parts writes -o FILE.pvtu, not '" + o.output + "'"
                              : "'" + o.output + "': a .pvtu is written with --parts N");
    if (o.parts > 0 && (o.order == 2 || surface || o.level_surfaces || o.stream))
      usage_error("--parts writes linear hexahedra, all levels, from a mesh in memory (not with --order 2, --layer, "
                  "--level-surfaces or --stream)");
    if (extension != ".vtu" && extension != ".pvtu" && extension != ".vtk" && extension != ".msh" && extension != ".mesh" &&
        !(surface && extension == ".off") && !(!surface && volume_format))
      internal::unknown_extension(o.output, surface ? ".vtu, .vtk, .msh, .mesh, .off"
                                                    : ".vtu, .vtk, .msh, .mesh, .inp, .exo, .e");
    if (o.order == 2 && extension == ".mesh")
      usage_error("cannot write '" + o.output + "': quadratic hexahedra are not written as Medit .mesh; "
                  "write .vtu, .vtk, .msh, .inp or .exo");
    if (o.order == 2 && o.quadratic_nodes == 27 && extension == ".inp")
      usage_error("cannot write '" + o.output + "': Abaqus and CalculiX take 20-node quadratic hexahedra (C3D20), "
                  "not 27-node ones; drop --quadratic-nodes 27");
  }
  if ((o.layer >= 0 || o.level_surfaces) && o.output.empty()) usage_error("--layer and --level-surfaces need -o FILE");
  if (o.parts > 0 && o.output.empty()) usage_error("--parts needs -o FILE.pvtu");
  if (o.feature_angle && o.solid_file.empty())
    usage_error("--feature-angle goes with a triangle-mesh solid (.stl, .off, .ply, .obj given alone)");
  if (!o.solid_file.empty() && (o.solid || o.skip_unsweepable))
    usage_error("--solid and --skip-unsweepable go with a CAD file; every solid of a triangle-mesh file is meshed");
  if (o.cad_file.empty() && o.solid_file.empty() && (o.solid || o.source_face || o.target_face || o.skip_unsweepable))
    usage_error("--solid, --source-face, --target-face and --skip-unsweepable go with a CAD file (.step, .stp, .brep, .brp)");
  if (!o.solid_file.empty() && (o.layer >= 0 || o.level_surfaces))
    usage_error("--layer and --level-surfaces do not apply to a triangle-mesh solid");
  if (!o.cad_file.empty() && (o.layer >= 0 || o.level_surfaces))
    usage_error("--layer and --level-surfaces do not apply to a CAD file: its solids' levels differ");
  if (o.stream && !o.streamable_output())
    usage_error("--stream writes -o FILE as binary .msh or as .vtu, all levels of linear hexahedra (not with "
                "--msh-ascii, --order 2, --layer or --level-surfaces)");
  if (o.stream && (!o.cad_file.empty() || !o.solid_file.empty()))
    usage_error("--stream applies to one sweep volume (a built-in case, a case file or two caps), not to a solid");
  return Request::mesh;
}

bool Options::streamable_output() const {
  const std::string extension = internal::lower_case_extension(output);
  return (extension == ".vtu" || (extension == ".msh" && !msh_ascii)) && order == 1 && layer < 0 && !level_surfaces;
}

} // namespace tool
} // namespace Sweep_mesher_3
