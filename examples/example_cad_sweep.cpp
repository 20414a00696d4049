// SPDX-License-Identifier: GPL-3.0-or-later
// A CAD part through STEP: a turned shaft (a cylinder, a cone and a thinner cylinder) built with
// OpenCASCADE, written as shaft.step, read back and meshed by the sweep the detection finds;
// the report names the source and target faces, and the mesh is written as shaft.vtu.
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/CAD/mesh_cad_file.h>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <array>
#include <cmath>
#include <iostream>

namespace SM = Sweep_mesher_3;

int main() {
  try {
    // The profile in the xz plane, revolved about z.
    BRepBuilderAPI_MakePolygon profile;
    for (const auto& xz : {std::array<double, 2>{0, 0}, {10, 0}, {10, 20}, {6, 30}, {6, 50}, {0, 50}})
      profile.Add(gp_Pnt(xz[0], 0, xz[1]));
    profile.Close();
    const TopoDS_Shape shaft = BRepPrimAPI_MakeRevol(BRepBuilderAPI_MakeFace(profile.Wire()).Face(),
                                                     gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2 * std::acos(-1.0)).Shape();
    SM::write_cad_file(shaft, "shaft.step");

    SM::Cad_mesh_options options;
    options.element_size = 1.5;
    const SM::Cad_mesh_result result = SM::mesh_cad_file("shaft.step", options);
    std::cout << SM::to_text(result);
    SM::write_hex_mesh("shaft.vtu", result.mesh, {{"scaled_jacobian", SM::scaled_jacobians(result.mesh)}});
    return result.quality.inverted == 0 ? 0 : 1;
  } catch (const SM::Sweep_error& e) {
    std::cerr << "example_cad_sweep: " << e.what() << "\n";
    return 1;
  }
}
