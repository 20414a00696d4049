// SPDX-License-Identifier: GPL-3.0-or-later
// CAD solids through OpenCASCADE: faces as parametric surfaces, the B-rep view, sweep
// detection and its refusals, and hex meshes of solids built with OpenCASCADE's modelling API,
// written to STEP and read back, checked against the solids (nodes on their faces, volume,
// conformity).
#include <Sweep_mesher_3/CAD/Occ_face_surface_3.h>
#include <Sweep_mesher_3/CAD/make_occ_brep_view.h>
#include <Sweep_mesher_3/CAD/read_cad_file.h>
#include <Sweep_mesher_3/sweep_detection.h>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <Geom_BSplineSurface.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

const double pi = std::acos(-1.0);

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "sweep_mesher_3_test_cad";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// The shape written as STEP and read back, as every test's solid is.
TopoDS_Shape through_step(const TopoDS_Shape& shape, const std::string& name) {
  const std::string path = scratch(name + ".step");
  write_cad_file(shape, path);
  return read_cad_file(path).shape;
}

// Throws Sweep_error with `code` and a message containing `part`.
template <class F>
void expect_error(F f, Error_code code, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no Sweep_error, expected one mentioning \"" << part << "\"";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

double distance(const K::Point_3& p, const gp_Pnt& q) {
  return std::sqrt(CGAL::squared_distance(p, K::Point_3(q.X(), q.Y(), q.Z())));
}

// A B-spline face through a bumpy grid over [0,10] x [0,8].
TopoDS_Face bspline_face(double z0) {
  TColgp_Array2OfPnt grid(1, 5, 1, 4);
  for (int i = 1; i <= 5; ++i)
    for (int j = 1; j <= 4; ++j)
      grid(i, j) = gp_Pnt(2.5 * (i - 1), 8.0 * (j - 1) / 3, z0 + 0.6 * std::sin(i * 1.3) * std::cos(j * 0.9));
  const Handle(Geom_BSplineSurface) s = GeomAPI_PointsToBSplineSurface(grid).Surface();
  return BRepBuilderAPI_MakeFace(s, 1e-7).Face();
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Faces as ParametricSurface_3.

TEST(CadFaceSurface, CylinderPointsAndDerivativesAreTheAnalyticOnes) {
  const TopoDS_Shape cylinder = through_step(BRepPrimAPI_MakeCylinder(2.0, 3.0).Shape(), "cylinder_surface");
  bool found = false;
  for (TopExp_Explorer x(cylinder, TopAbs_FACE); x.More(); x.Next()) {
    const TopoDS_Face face = TopoDS::Face(x.Current());
    const Occ_face_surface_3<K> s(face);
    if (s.type() != GeomAbs_Cylinder) continue;
    found = true;
    EXPECT_NEAR(CGAL::to_double(s.domain().u_min), 0, 1e-12);
    EXPECT_NEAR(CGAL::to_double(s.domain().u_max), 2 * pi, 1e-12);
    EXPECT_NEAR(CGAL::to_double(s.domain().v_max - s.domain().v_min), 3, 1e-12);
    for (double u : {0.0, 1.0, 2.5, 6.0})
      for (double v : {0.0, 1.5, 3.0}) {
        const K::Point_3 p = s(u, v);
        EXPECT_NEAR(p.x(), 2 * std::cos(u), 1e-12);
        EXPECT_NEAR(p.y(), 2 * std::sin(u), 1e-12);
        EXPECT_NEAR(p.z(), v, 1e-12);
        const K::Vector_3 du = s.du(u, v), dv = s.dv(u, v);
        EXPECT_NEAR(du.x(), -2 * std::sin(u), 1e-12);
        EXPECT_NEAR(du.y(), 2 * std::cos(u), 1e-12);
        EXPECT_NEAR(du.z(), 0, 1e-12);
        EXPECT_NEAR(dv.z(), 1, 1e-12);
      }
  }
  EXPECT_TRUE(found);
}

TEST(CadFaceSurface, BsplineDerivativesMatchDifferencesAndTheMirrorFlipsU) {
  const TopoDS_Face face = bspline_face(0);
  const Occ_face_surface_3<K> s(face), m(face, true);
  EXPECT_EQ(s.type(), GeomAbs_BSplineSurface);
  EXPECT_EQ(m.domain().u_min, -s.domain().u_max);
  EXPECT_EQ(m.domain().u_max, -s.domain().u_min);
  const double h = 1e-6;
  for (double a : {0.2, 0.5, 0.8})
    for (double b : {0.1, 0.6}) {
      const double u = CGAL::to_double(s.domain().u_min + a * (s.domain().u_max - s.domain().u_min));
      const double v = CGAL::to_double(s.domain().v_min + b * (s.domain().v_max - s.domain().v_min));
      const K::Vector_3 fd_u = (s(u + h, v) - s(u - h, v)) / (2 * h), fd_v = (s(u, v + h) - s(u, v - h)) / (2 * h);
      EXPECT_LT(std::sqrt((s.du(u, v) - fd_u).squared_length()), 1e-6 * std::sqrt(fd_u.squared_length()));
      EXPECT_LT(std::sqrt((s.dv(u, v) - fd_v).squared_length()), 1e-6 * std::sqrt(fd_v.squared_length()));
      EXPECT_EQ(m(-u, v), s(u, v));
      EXPECT_EQ(m.du(-u, v), -s.du(u, v));
      EXPECT_EQ(m.dv(-u, v), s.dv(u, v));
    }
}

// du x dv is the surface's normal: OpenCASCADE reverses the face in the solid where that
// normal points inwards, and the model does not flip it back.
TEST(CadFaceSurface, ReversedFacesKeepTheSurfaceNormal) {
  const TopoDS_Shape box = through_step(BRepPrimAPI_MakeBox(gp_Pnt(1, 2, 3), 2, 3, 4).Shape(), "box_normals");
  const K::Point_3 centre(2, 3.5, 5);
  int reversed = 0;
  for (TopExp_Explorer x(box, TopAbs_FACE); x.More(); x.Next()) {
    const TopoDS_Face face = TopoDS::Face(x.Current());
    const Occ_face_surface_3<K> s(face);
    const double u = CGAL::to_double((s.domain().u_min + s.domain().u_max) / 2);
    const double v = CGAL::to_double((s.domain().v_min + s.domain().v_max) / 2);
    const K::Vector_3 n = CGAL::cross_product(s.du(u, v), s.dv(u, v));
    const bool outwards = n * (s(u, v) - centre) > 0;
    EXPECT_EQ(outwards, face.Orientation() == TopAbs_FORWARD);
    reversed += face.Orientation() == TopAbs_REVERSED;
  }
  EXPECT_EQ(reversed, 3);
}

// ---------------------------------------------------------------------------------------------
// The B-rep view of OpenCASCADE shapes.

TEST(CadBrepView, BoxHasRightAnglesAndEveryEdgeOnTwoFaces) {
  const auto model = make_occ_brep_view(through_step(BRepPrimAPI_MakeBox(2, 3, 4).Shape(), "box_view"));
  const Brep_view& v = model.view;
  ASSERT_EQ(v.vertices.size(), 8u);
  ASSERT_EQ(v.edges.size(), 12u);
  ASSERT_EQ(v.faces.size(), 6u);
  ASSERT_EQ(v.solids.size(), 1u);
  EXPECT_EQ(v.solids[0].faces.size(), 6u);
  std::vector<int> uses(12, 0);
  for (const auto& f : v.faces) {
    EXPECT_EQ(f.surface_type, "plane");
    EXPECT_TRUE(f.planar);
    ASSERT_EQ(f.loops.size(), 1u);
    ASSERT_EQ(f.loops[0].coedges.size(), 4u);
    for (const auto& c : f.loops[0].coedges) {
      EXPECT_NEAR(c.angle, pi / 2, 1e-9);
      ++uses[c.edge];
    }
  }
  for (std::size_t e = 0; e < 12; ++e) {
    EXPECT_EQ(uses[e], 2) << "edge " << e;
    EXPECT_NEAR(v.edges[e].length, std::sqrt(std::pow(v.edges[e].samples.back()[0] - v.edges[e].samples.front()[0], 2) +
                                              std::pow(v.edges[e].samples.back()[1] - v.edges[e].samples.front()[1], 2) +
                                              std::pow(v.edges[e].samples.back()[2] - v.edges[e].samples.front()[2], 2)), 1e-12);
  }
  double area = 0;
  for (const auto& f : v.faces) area += f.area;
  EXPECT_NEAR(area, 2 * (6 + 8 + 12), 1e-9);
}

TEST(CadBrepView, CylinderSideWalksItsSeamBothWays) {
  const auto model = make_occ_brep_view(through_step(BRepPrimAPI_MakeCylinder(1.0, 2.0).Shape(), "cylinder_view"));
  const Brep_view& v = model.view;
  ASSERT_EQ(v.faces.size(), 3u);
  int sides = 0;
  for (const auto& f : v.faces) {
    ASSERT_EQ(f.loops.size(), 1u);
    const auto& loop = f.loops[0].coedges;
    if (f.surface_type == "cylinder") {
      ++sides;
      ASSERT_EQ(loop.size(), 4u);
      int seam = -1;
      for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(loop[i].angle, pi / 2, 1e-9);
        for (std::size_t j = i + 1; j < 4; ++j)
          if (loop[i].edge == loop[j].edge) {
            seam = int(loop[i].edge);
            EXPECT_NE(loop[i].reversed, loop[j].reversed);
            EXPECT_EQ(j, i + 2);
          }
      }
      EXPECT_GE(seam, 0);
      const auto q = four_sided_corners(v, std::size_t(&f - v.faces.data()));
      EXPECT_TRUE(q.four_sided) << q.reason;
    } else {
      EXPECT_EQ(f.surface_type, "plane");
      ASSERT_EQ(loop.size(), 1u);
      EXPECT_NEAR(loop[0].angle, pi, 1e-9);
      EXPECT_NEAR(v.edges[loop[0].edge].length, 2 * pi, 1e-9);
      EXPECT_EQ(v.edges[loop[0].edge].source, v.edges[loop[0].edge].target);
    }
  }
  EXPECT_EQ(sides, 1);
}

TEST(CadBrepView, SphereHasTwoPolesAndASeam) {
  const auto model = make_occ_brep_view(through_step(BRepPrimAPI_MakeSphere(1.5).Shape(), "sphere_view"));
  const Brep_view& v = model.view;
  ASSERT_EQ(v.faces.size(), 1u);
  EXPECT_EQ(v.faces[0].surface_type, "sphere");
  int poles = 0;
  for (const auto& c : v.faces[0].loops.at(0).coedges) poles += v.edges[c.edge].degenerate;
  EXPECT_EQ(poles, 2);
  const auto q = four_sided_corners(v, 0);
  EXPECT_FALSE(q.four_sided);
  EXPECT_NE(q.reason.find("pole"), std::string::npos) << q.reason;
}

// ---------------------------------------------------------------------------------------------
// Files.

TEST(CadFile, BadFilesGetClearErrors) {
  expect_error([] { read_cad_file(scratch("missing.step")); }, Error_code::io_error, "cannot open");
  {
    std::ofstream(scratch("empty.step"));
  }
  expect_error([] { read_cad_file(scratch("empty.step")); }, Error_code::parse_error, "empty");
  {
    std::ofstream(scratch("garbage.step")) << "this is not ISO-10303-21\n";
  }
  expect_error([] { read_cad_file(scratch("garbage.step")); }, Error_code::parse_error, "not a readable STEP file");
  {
    std::ofstream(scratch("garbage.brep")) << "nonsense\n";
  }
  expect_error([] { read_cad_file(scratch("garbage.brep")); }, Error_code::parse_error, "not a readable BREP file");
  expect_error([] { read_cad_file(scratch("part.iges")); }, Error_code::invalid_argument, "unknown CAD file extension");
  // A lone face is no solid.
  write_cad_file(bspline_face(0), scratch("face.step"));
  expect_error([] { read_cad_file(scratch("face.step")); }, Error_code::parse_error, "holds no solid");
}

TEST(CadFile, StepLengthUnitsAreKept) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(1, 0, 0), 2, 3, 4).Shape();
  for (const auto& [unit, name] : {std::pair<std::string, std::string>{"MM", "millimetre"}, {"M", "metre"}, {"INCH", "inch"}}) {
    write_cad_file(box, scratch("unit_" + unit + ".step"), unit);
    const Cad_file f = read_cad_file(scratch("unit_" + unit + ".step"));
    EXPECT_EQ(f.length_unit, name);
    EXPECT_EQ(f.format, "STEP");
    const auto model = make_occ_brep_view(f.shape);
    double xmax = -1e300;
    for (const auto& vertex : model.view.vertices) xmax = std::max(xmax, vertex.point[0]);
    EXPECT_NEAR(xmax, 3.0, 1e-9) << unit;
  }
  write_cad_file(box, scratch("box.brep"));
  const Cad_file b = read_cad_file(scratch("box.brep"));
  EXPECT_EQ(b.format, "BREP");
  EXPECT_EQ(b.length_unit, "");
}
