// SPDX-License-Identifier: GPL-3.0-or-later
// Writes a box as STEP in metres and reads it back through the installed CAD component: exits 0
// when the unit and the box's extent come back, as a user's program would see them.
#include <Sweep_mesher_3/CAD/make_occ_brep_view.h>
#include <Sweep_mesher_3/CAD/read_cad_file.h>
#include <BRepPrimAPI_MakeBox.hxx>
#include <algorithm>
#include <cmath>

int main() {
  namespace SM = Sweep_mesher_3;
  SM::write_cad_file(BRepPrimAPI_MakeBox(1, 2, 3).Shape(), "box.step", "M");
  const SM::Cad_file file = SM::read_cad_file("box.step");
  double zmax = 0;
  for (const auto& v : SM::make_occ_brep_view(file.shape).view.vertices) zmax = std::max(zmax, v.point[2]);
  return file.length_unit == "metre" && std::abs(zmax - 3) < 1e-12 ? 0 : 1;
}
