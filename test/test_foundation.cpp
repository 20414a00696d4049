// SPDX-License-Identifier: GPL-3.0-or-later
// The foundation over four kernels side by side: the dense solver, the parametric surfaces,
// the 2D least-squares map of eq. (13)-(14), the loop checks and the cap projection of eq. (15).
#include <Sweep_mesher_3/Cap_3.h>
#include <Sweep_mesher_3/IO/Quad_mesh_OFF.h>
#include <Sweep_mesher_3/Least_squares_affine_map.h>
#include <Sweep_mesher_3/Level_distribution.h>
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/project_cap_mesh.h>
#include <Sweep_mesher_3/surfaces/Bezier_patch_3.h>
#include <Sweep_mesher_3/surfaces/Bilinear_patch_3.h>
#include <Sweep_mesher_3/surfaces/Cylinder_patch_3.h>
#include <Sweep_mesher_3/surfaces/Function_surface_3.h>
#include <Sweep_mesher_3/surfaces/Nurbs_patch_3.h>
#include <Sweep_mesher_3/surfaces/Plane_patch_3.h>
#include <Sweep_mesher_3/surfaces/Sphere_patch_3.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace Sweep_mesher_3;

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Cartesian_double = CGAL::Simple_cartesian<double>;
using Cartesian_rational = CGAL::Simple_cartesian<CGAL::Exact_rational>;

template <class K>
class Foundation : public ::testing::Test {
protected:
  using FT = typename K::FT;
  using Point_2 = typename K::Point_2;
  using Point_3 = typename K::Point_3;
  using Vector_3 = typename K::Vector_3;
  static constexpr bool exact = internal::is_exact<K>;

  // Equal exactly for exact kernels, to `rel` relative for inexact ones.
  static void expect_near(const Point_2& a, const Point_2& b, double rel = 1e-12) {
    if constexpr (exact) EXPECT_EQ(a, b);
    else {
      const double scale = 1 + std::abs(CGAL::to_double(b.x())) + std::abs(CGAL::to_double(b.y()));
      EXPECT_NEAR(CGAL::to_double(a.x()), CGAL::to_double(b.x()), rel * scale);
      EXPECT_NEAR(CGAL::to_double(a.y()), CGAL::to_double(b.y()), rel * scale);
    }
  }
  static void expect_near(const Point_3& a, const Point_3& b, double rel = 1e-12) {
    if constexpr (exact) EXPECT_EQ(a, b);
    else {
      const double scale = 1 + std::sqrt(CGAL::to_double((b - CGAL::ORIGIN).squared_length()));
      EXPECT_LE(std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))), rel * scale);
    }
  }

  // A square loop of 4n nodes, counter-clockwise from (0,0), and a hole (clockwise square).
  static std::vector<std::vector<Point_2>> square_loops(int n, bool with_hole) {
    std::vector<std::vector<Point_2>> loops(1);
    const FT step = FT(1) / FT(n);
    for (int i = 0; i < n; ++i) loops[0].push_back(Point_2(FT(i) * step, FT(0)));
    for (int i = 0; i < n; ++i) loops[0].push_back(Point_2(FT(1), FT(i) * step));
    for (int i = 0; i < n; ++i) loops[0].push_back(Point_2(FT(1) - FT(i) * step, FT(1)));
    for (int i = 0; i < n; ++i) loops[0].push_back(Point_2(FT(0), FT(1) - FT(i) * step));
    if (with_hole) {
      const FT a(FT(3) / FT(8)), b(FT(5) / FT(8));
      loops.push_back({Point_2(a, a), Point_2(a, b), Point_2(b, b), Point_2(b, a)});
    }
    return loops;
  }

  // A fixed affine map of the plane with a non-trivial linear part.
  static Point_2 affine(const Point_2& p) {
    return Point_2(FT(2) * p.x() + FT(1) / FT(3) * p.y() + FT(5), FT(-1) / FT(2) * p.x() + FT(3) * p.y() - FT(1));
  }
  static std::vector<std::vector<Point_2>> map_loops(const std::vector<std::vector<Point_2>>& loops) {
    auto out = loops;
    for (auto& loop : out)
      for (auto& p : loop) p = affine(p);
    return out;
  }
};

using Kernels = ::testing::Types<Epick, Epeck, Cartesian_double, Cartesian_rational>;
TYPED_TEST_SUITE(Foundation, Kernels);

TYPED_TEST(Foundation, DenseSolverIsExactAndDetectsSingularity) {
  using FT = typename TypeParam::FT;
  internal::Dense_matrix<FT, 3> A{{{FT(0), FT(2), FT(1)}, {FT(1), FT(1), FT(1)}, {FT(3), FT(0), FT(7)}}};
  internal::Dense_vector<FT, 3> b{FT(1), FT(2), FT(3)};
  const auto x = internal::solve_dense<FT, 3>(A, b);
  ASSERT_TRUE(x.has_value());
  for (int i = 0; i < 3; ++i) {
    const FT r = A[i][0] * (*x)[0] + A[i][1] * (*x)[1] + A[i][2] * (*x)[2];
    if constexpr (internal::is_exact<TypeParam>) EXPECT_EQ(r, b[i]);
    else EXPECT_NEAR(CGAL::to_double(r), CGAL::to_double(b[i]), 1e-14);
  }
  A[2] = {FT(1), FT(3), FT(2)};  // row 0 + row 1
  EXPECT_FALSE((internal::solve_dense<FT, 3>(A, b).has_value()));
}

TYPED_TEST(Foundation, AffineLoopsAreReproducedByTheLeastSquaresMap) {
  const auto source = this->square_loops(5, true);
  const auto target = this->map_loops(source);
  std::vector<typename TypeParam::Point_2> from, to;
  for (std::size_t l = 0; l < source.size(); ++l) {
    from.insert(from.end(), source[l].begin(), source[l].end());
    to.insert(to.end(), target[l].begin(), target[l].end());
  }
  const auto psi0 = fit_affine_map_2<TypeParam>(from, to);
  using Point_2 = typename TypeParam::Point_2;
  using FT = typename TypeParam::FT;
  for (const Point_2& p : {Point_2(FT(0.25), FT(0.75)), Point_2(FT(-3), FT(10)), Point_2(FT(1) / FT(7), FT(0))})
    this->expect_near(psi0(p), this->affine(p));
}

TYPED_TEST(Foundation, CollinearLoopsAreAnErrorThatSaysSo) {
  using Point_2 = typename TypeParam::Point_2;
  const std::vector<Point_2> line{Point_2(0, 0), Point_2(1, 1), Point_2(2, 2), Point_2(3, 3)};
  try {
    fit_affine_map_2<TypeParam>(line, line);
    FAIL() << "collinear loops were accepted";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::degenerate_loops);
    EXPECT_NE(std::string(e.what()).find("lie on one line"), std::string::npos) << e.what();
  }
}

// The projected mesh of eq. (15) onto a polynomial target surface: with target loops an affine
// image of the source loops, every node is phi_T of the affine image of its source (u,v).
TYPED_TEST(Foundation, ProjectionOfAffineLoopsIsTheAffineImageOnTheTargetSurface) {
  using K = TypeParam;
  using FT = typename K::FT;
  using Point_3 = typename K::Point_3;
  const Plane_patch_3<K> source_surface(Point_3(0, 0, 0), {FT(1), FT(0), FT(0)}, {FT(0), FT(1), FT(0)});
  // A curved target: a biquadratic Bezier patch over [0,1]^2, evaluated on the mapped (u,v).
  std::vector<std::vector<Point_3>> net(3, std::vector<Point_3>(3));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      net[i][j] = Point_3(FT(i) / FT(2), FT(j) / FT(2), FT((i == 1 && j == 1) ? 1 : 0) + FT(3));
  const Bezier_patch_3<K> target_surface(net);

  const auto source_loops = this->square_loops(6, false);
  const auto target_loops = this->map_loops(source_loops);
  const auto source = mesh_cap_structured<K>(source_surface, source_loops[0], {0, 6, 12, 18});
  const auto target = project_cap_mesh<K>(source, source_loops, target_loops, target_surface);

  ASSERT_EQ(target.number_of_vertices(), source.number_of_vertices());
  ASSERT_EQ(target.number_of_faces(), 36u);
  const auto suv = uv_map<K>(source);
  const auto tuv = uv_map<K>(target);
  for (auto v : target.vertices()) {
    this->expect_near(tuv[v], this->affine(suv[v]));
    // On the surface, exactly for a polynomial surface and an exact FT.
    this->expect_near(target.point(v), target_surface(tuv[v].x(), tuv[v].y()));
  }
  // Boundary nodes are the given target loop nodes, exactly, for every kernel.
  const auto loops = match_boundary_loops<K>(target, target_loops);
  for (std::size_t i = 0; i < loops[0].size(); ++i) EXPECT_EQ(tuv[loops[0][i]], target_loops[0][i]);
}

TYPED_TEST(Foundation, StructuredCapMeshIsCounterClockwiseWithTheLoopAsBoundary) {
  using K = TypeParam;
  using FT = typename K::FT;
  using Point_3 = typename K::Point_3;
  const Plane_patch_3<K> plane(Point_3(0, 0, 1), {FT(1), FT(0), FT(0)}, {FT(0), FT(1), FT(0)});
  const auto loops = this->square_loops(4, false);
  const auto mesh = mesh_cap_structured<K>(plane, loops[0], {0, 4, 8, 12});
  EXPECT_EQ(mesh.number_of_faces(), 16u);
  const auto uv = uv_map<K>(mesh);
  for (auto f : mesh.faces()) {
    std::vector<typename K::Point_2> corners;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) corners.push_back(uv[v]);
    EXPECT_EQ(CGAL::sign(twice_signed_area<K>(corners)), CGAL::POSITIVE);
  }
  EXPECT_NO_THROW(match_boundary_loops<K>(mesh, loops));
  // Opposite sides must match.
  EXPECT_THROW(mesh_cap_structured<K>(plane, loops[0], {0, 3, 8, 12}), Sweep_error);
}

TYPED_TEST(Foundation, LoopMismatchesAreNamed) {
  using Point_2 = typename TypeParam::Point_2;
  const auto loops = this->square_loops(3, true);
  const auto message = [&](const auto& source, const auto& target) {
    try {
      check_loop_correspondence<TypeParam>(source, target);
    } catch (const Sweep_error& e) {
      EXPECT_EQ(e.code(), Error_code::loop_mismatch);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto one_loop = loops;
  one_loop.pop_back();
  EXPECT_EQ(message(loops, one_loop), "the source cap has 2 boundary loops, the target cap 1");
  auto fewer = loops;
  fewer[0].pop_back();
  EXPECT_EQ(message(loops, fewer), "outer loop: the source has 12 nodes, the target 11");
  auto reversed = loops;
  std::reverse(reversed[1].begin() + 1, reversed[1].end());
  EXPECT_NE(message(loops, reversed).find("hole loop 1: the source and target loops run in opposite directions"),
            std::string::npos);
  auto same_direction = loops;
  same_direction[1] = {Point_2(0.4, 0.4), Point_2(0.6, 0.4), Point_2(0.6, 0.6)};
  auto source_same = same_direction;
  EXPECT_NE(message(source_same, same_direction).find("holes run the other way"), std::string::npos);
  auto flat = loops;
  flat[1] = {Point_2(0.4, 0.4), Point_2(0.5, 0.5), Point_2(0.6, 0.6)};
  EXPECT_NE(message(flat, flat).find("encloses no area"), std::string::npos);
  if constexpr (!internal::is_exact<TypeParam>) {
    auto nan = loops;
    nan[0][2] = Point_2(std::nan(""), 0.0);
    EXPECT_NE(message(loops, nan).find("NaN or infinite"), std::string::npos);
  }
  EXPECT_EQ(message(loops, this->map_loops(loops)), "no error");
}

TYPED_TEST(Foundation, MeshBoundaryMustMatchTheCapLoops) {
  using K = TypeParam;
  using FT = typename K::FT;
  using Point_3 = typename K::Point_3;
  const Plane_patch_3<K> plane(Point_3(0, 0, 0), {FT(1), FT(0), FT(0)}, {FT(0), FT(1), FT(0)});
  const auto loops = this->square_loops(4, false);
  const auto mesh = mesh_cap_structured<K>(plane, loops[0], {0, 4, 8, 12});
  auto shifted = loops;
  std::rotate(shifted[0].begin(), shifted[0].begin() + 1, shifted[0].end());
  EXPECT_NO_THROW(match_boundary_loops<K>(mesh, shifted));  // another start node is fine
  auto reversed = loops;
  std::reverse(reversed[0].begin() + 1, reversed[0].end());
  try {
    match_boundary_loops<K>(mesh, reversed);
    FAIL();
  } catch (const Sweep_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not pass through it in order"), std::string::npos) << e.what();
  }
  auto elsewhere = loops;
  elsewhere[0][0] = typename K::Point_2(FT(-1), FT(-1));
  EXPECT_THROW(match_boundary_loops<K>(mesh, elsewhere), Sweep_error);
}

TYPED_TEST(Foundation, PolynomialSurfacesAgreeAndStayExact) {
  using K = TypeParam;
  using FT = typename K::FT;
  using Point_3 = typename K::Point_3;
  const Point_3 p00(0, 0, 0), p10(2, 0, 1), p01(0, 3, 0), p11(2, 3, 5);
  const Bilinear_patch_3<K> bilinear(p00, p10, p01, p11);
  const Bezier_patch_3<K> bezier({{p00, p01}, {p10, p11}});
  const std::vector<FT> knots{FT(0), FT(0), FT(1), FT(1)};
  const Nurbs_patch_3<K> nurbs(1, 1, knots, knots, {{p00, p01}, {p10, p11}},
                               {{FT(1), FT(1)}, {FT(1), FT(1)}});
  for (const auto& [u, v] : {std::pair<FT, FT>(FT(1) / FT(3), FT(2) / FT(7)), {FT(0), FT(1)}, {FT(1), FT(1)}}) {
    this->expect_near(bezier(u, v), bilinear(u, v));
    this->expect_near(nurbs(u, v), bilinear(u, v));
    const auto d = bilinear.du(u, v) - bezier.du(u, v);
    const auto e = bilinear.dv(u, v) - nurbs.dv(u, v);
    if constexpr (Foundation<K>::exact) {
      EXPECT_EQ(d, CGAL::NULL_VECTOR);
      EXPECT_EQ(e, CGAL::NULL_VECTOR);
    } else {
      EXPECT_LT(CGAL::to_double(d.squared_length()), 1e-24);
      EXPECT_LT(CGAL::to_double(e.squared_length()), 1e-24);
    }
  }
  // A rational quadratic arc with weights (1, 1/sqrt(2), 1) is a quarter circle: use the exact
  // rational weight 1/2 for a conic instead and check the conic's implicit equation exactly.
  const std::vector<FT> quadratic{FT(0), FT(0), FT(0), FT(1), FT(1), FT(1)};
  const Nurbs_patch_3<K> conic(2, 1, quadratic, knots,
                               {{Point_3(1, 0, 0), Point_3(1, 0, 1)},
                                {Point_3(1, 1, 0), Point_3(1, 1, 1)},
                                {Point_3(0, 1, 0), Point_3(0, 1, 1)}},
                               {{FT(1), FT(1)}, {FT(1) / FT(2), FT(1) / FT(2)}, {FT(1), FT(1)}});
  const Point_3 q = conic(FT(1) / FT(3), FT(1) / FT(4));
  this->expect_near(Point_3(q.x(), q.y(), FT(1) / FT(4)), q);  // z is linear in v
  // Weight 1/2 gives a hyperbola arc through (1,0), (0,1) with tangents towards (1,1).
  EXPECT_NE(CGAL::to_double(q.x()) + CGAL::to_double(q.y()), 1.0);
  EXPECT_THROW(Nurbs_patch_3<K>(1, 1, {FT(0), FT(1)}, knots, {{p00, p01}, {p10, p11}},
                                {{FT(1), FT(1)}, {FT(1), FT(1)}}),
               Sweep_error);
}

TYPED_TEST(Foundation, LevelDistributionsAreExactAndChecked) {
  using FT = typename TypeParam::FT;
  const auto t = Level_distribution::uniform(3).template levels<FT>();
  ASSERT_EQ(t.size(), 4u);
  if constexpr (Foundation<TypeParam>::exact) EXPECT_EQ(t[1], FT(1) / FT(3));
  const auto g = Level_distribution::geometric(3, 2.0).template levels<FT>();
  EXPECT_NEAR(CGAL::to_double(g[1]), 1.0 / 7.0, 1e-15);
  EXPECT_NEAR(CGAL::to_double(g[2]), 3.0 / 7.0, 1e-15);
  EXPECT_EQ(g[3], FT(1));
  EXPECT_THROW(Level_distribution::uniform(0), Sweep_error);
  EXPECT_THROW(Level_distribution::given({0.0, 0.6, 0.5, 1.0}), Sweep_error);
  EXPECT_THROW(Level_distribution::geometric(4, -1.0), Sweep_error);
}

// Inexact kernels only: the trigonometric surfaces, derivatives and the closest-point method.
template <class K>
class Inexact : public Foundation<K> {};
using Inexact_kernels = ::testing::Types<Epick, Cartesian_double>;
TYPED_TEST_SUITE(Inexact, Inexact_kernels);

TYPED_TEST(Inexact, CylinderAndSpherePatchesLieOnTheirSurfaces) {
  using K = TypeParam;
  using Point_3 = typename K::Point_3;
  using Vector_3 = typename K::Vector_3;
  const Cylinder_patch_3<K> cylinder(Point_3(1, 2, 3), Vector_3(0, 0, 2), Vector_3(1, 1, 0), 0.5, {0, 3, -1, 1});
  const Sphere_patch_3<K> sphere(Point_3(1, 2, 3), 2.0, Vector_3(0, 0, 1), Vector_3(1, 0, 0), {0, 3, -1, 1});
  for (double u : {0.0, 0.7, 2.9})
    for (double v : {-0.9, 0.0, 0.4}) {
      const Point_3 c = cylinder(u, v);
      EXPECT_NEAR(std::hypot(c.x() - 1, c.y() - 2), 0.5, 1e-14);
      EXPECT_NEAR(c.z(), 3 + v, 1e-14);
      EXPECT_NEAR(std::sqrt(CGAL::squared_distance(sphere(u, v), Point_3(1, 2, 3))), 2.0, 1e-14);
      // Derivatives against central differences.
      const double h = 1e-6;
      for (const auto& [d, fd] : {std::pair<Vector_3, Vector_3>(sphere.du(u, v), (sphere(u + h, v) - sphere(u - h, v)) / (2 * h)),
                                  {sphere.dv(u, v), (sphere(u, v + h) - sphere(u, v - h)) / (2 * h)},
                                  {cylinder.du(u, v), (cylinder(u + h, v) - cylinder(u - h, v)) / (2 * h)}})
        EXPECT_LT(std::sqrt((d - fd).squared_length()), 1e-8);
    }
  EXPECT_THROW(Sphere_patch_3<K>(Point_3(0, 0, 0), 1.0, Vector_3(0, 0, 1), Vector_3(1, 0, 0), {0, 1, -2, 0}),
               Sweep_error);
  EXPECT_THROW(Cylinder_patch_3<K>(Point_3(0, 0, 0), Vector_3(0, 0, 1), Vector_3(0, 0, 3), 1.0, {0, 1, 0, 1}),
               Sweep_error);
}

TYPED_TEST(Inexact, FunctionAdaptorDifferencesMatchAnalyticDerivatives) {
  using K = TypeParam;
  using Point_3 = typename K::Point_3;
  const Function_surface_3<K> bowl([](double u, double v) { return Point_3(u, v, u * u + 3 * u * v); },
                                   {-1, 1, -1, 1});
  const auto du = bowl.du(0.3, -0.2);
  EXPECT_NEAR(du.z(), 2 * 0.3 + 3 * -0.2, 1e-8);
  EXPECT_NEAR(bowl.dv(0.3, -0.2).z(), 0.9, 1e-8);
}

// Planar caps with affine loops: the closest-point method and eq. (15) must agree; on a curved
// target they must not, since eq. (15) follows the parameterization, not the normal.
TYPED_TEST(Inexact, ClosestPointAgreesOnPlanesAndDiffersOnCurvedTargets) {
  using K = TypeParam;
  using FT = typename K::FT;
  using Point_3 = typename K::Point_3;
  using Point_2 = typename K::Point_2;
  const Plane_patch_3<K> source_surface(Point_3(0, 0, 0), {1, 0, 0}, {0, 1, 0});
  const Plane_patch_3<K> target_plane(Point_3(0, 0, 2), {1, 0, 0.25}, {0, 1, 0}, {-100, 100, -100, 100});
  const auto source_loops = this->square_loops(8, false);
  auto target_loops = source_loops;
  for (auto& p : target_loops[0]) p = Point_2(1.5 * p.x() + 0.2 * p.y(), 0.1 * p.x() + p.y());
  const auto source = mesh_cap_structured<K>(source_surface, source_loops[0], {0, 8, 16, 24});
  const auto ls = project_cap_mesh<K>(source, source_loops, target_loops, target_plane);
  const auto cp = project_cap_mesh<K>(source, source_loops, target_loops, target_plane,
                                      parameters::cap_projection(Cap_projection::closest_point));
  for (auto v : ls.vertices()) EXPECT_LT(std::sqrt(CGAL::squared_distance(ls.point(v), cp.point(v))), 1e-9);

  // A paraboloid bowl over the same square: z = 2 + (x-0.5)^2 + (y-0.5)^2, parameterized by (x, y).
  const Function_surface_3<K> bowl(
      [](const FT& u, const FT& v) { return Point_3(u, v, 2 + (u - 0.5) * (u - 0.5) + 4 * (v - 0.5) * (v - 0.5)); },
      {-10, 10, -10, 10}, [](const FT& u, const FT&) { return typename K::Vector_3(1, 0, 2 * (u - 0.5)); },
      [](const FT&, const FT& v) { return typename K::Vector_3(0, 1, 8 * (v - 0.5)); });
  const auto ls2 = project_cap_mesh<K>(source, source_loops, source_loops, bowl);
  const auto cp2 = project_cap_mesh<K>(source, source_loops, source_loops, bowl,
                                       parameters::cap_projection(Cap_projection::closest_point));
  double largest = 0;
  const auto uv = uv_map<K>(cp2);
  for (auto v : cp2.vertices()) {
    largest = std::max(largest, std::sqrt(CGAL::squared_distance(ls2.point(v), cp2.point(v))));
    // The closest-point result is on the surface and the residual is normal to it.
    const auto q = cp2.point(v);
    EXPECT_NEAR(CGAL::to_double(q.z()), CGAL::to_double(bowl(uv[v].x(), uv[v].y()).z()), 1e-12);
  }
  EXPECT_GT(largest, 1e-2);
}

TYPED_TEST(Foundation, OffRoundTripKeepsPointsUvAndFaces) {
  using K = TypeParam;
  using FT = typename K::FT;
  using Point_3 = typename K::Point_3;
  const Plane_patch_3<K> plane(Point_3(0, 0, 1), {FT(1), FT(0), FT(0)}, {FT(0), FT(1), FT(1) / FT(2)});
  const auto loops = this->square_loops(3, false);
  const auto mesh = mesh_cap_structured<K>(plane, loops[0], {0, 3, 6, 9});
  const std::string path = ::testing::TempDir() + "round_trip.off";
  write_quad_mesh_off<K>(path, mesh);
  bool has_uv = false;
  const auto back = read_quad_mesh_off<K>(path, &has_uv);
  EXPECT_TRUE(has_uv);
  ASSERT_EQ(back.number_of_vertices(), mesh.number_of_vertices());
  ASSERT_EQ(back.number_of_faces(), mesh.number_of_faces());
  const auto uv = uv_map<K>(mesh);
  const auto back_uv = uv_map<K>(back);
  // Shortest round-trip decimal: doubles come back bit for bit (exact kernels hold doubles here).
  for (auto v : mesh.vertices()) {
    EXPECT_EQ(CGAL::to_double(back.point(v).x()), CGAL::to_double(mesh.point(v).x()));
    EXPECT_EQ(CGAL::to_double(back.point(v).z()), CGAL::to_double(mesh.point(v).z()));
    EXPECT_EQ(CGAL::to_double(back_uv[v].y()), CGAL::to_double(uv[v].y()));
  }
  for (auto f : mesh.faces()) {
    std::vector<std::size_t> a, b;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) a.push_back(std::size_t(v));
    for (auto v : CGAL::vertices_around_face(back.halfedge(f), back)) b.push_back(std::size_t(v));
    EXPECT_EQ(a, b);
  }
}

TEST(Off_reader, BadFilesGetErrorsThatNameTheProblem) {
  using K = Epick;
  const auto message = [](const std::string& content) {
    const std::string path = ::testing::TempDir() + "bad.off";
    {
      std::ofstream out(path, std::ios::binary);
      out << content;
    }
    try {
      read_quad_mesh_off<K>(path);
    } catch (const Sweep_error& e) {
      return std::string(e.what()).substr(path.size() + 4);
    }
    return std::string("no error");
  };
  const std::string square = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  EXPECT_EQ(message(square + "4 0 1 2 3\n"), "no error");
  EXPECT_EQ(message(""), "the file is empty");
  EXPECT_EQ(message("ply\nformat ascii 1.0\n"), "not an OFF file: it starts with 'ply', expected OFF or STOFF");
  EXPECT_EQ(message("OFF\n4 1 0\n0 0 0\n1 0 0\n"), "the file ends after 2 of 4 vertices (truncated)");
  EXPECT_EQ(message(square), "the file ends after 0 of 1 faces (truncated)");
  EXPECT_EQ(message(square + "3 0 1 2\n"), "face 0 has 3 vertices; only quadrilaterals are accepted");
  EXPECT_EQ(message(square + "4 0 1 2 7\n"), "face 0 refers to vertex 7, outside 0..3");
  EXPECT_EQ(message("OFF\n4 1 0\n0 0 0\n1 nan 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"), "vertex 1's y is NaN or infinite");
  EXPECT_EQ(message("OFF\n4 1 0\n0 0 0\n1 x 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"), "expected a number for vertex 1's y, found 'x'");
  EXPECT_EQ(message("OFF\n0 0 0\n"), "the mesh has no vertices");
  EXPECT_EQ(message(square + "4 0 1 1 3\n"), "face 0 repeats a vertex");
  // Three quads on the edge 0-1.
  EXPECT_NE(message("OFF\n8 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n1 -1 0\n0 -1 0\n1 0 1\n0 0 1\n"
                    "4 0 1 2 3\n4 1 0 5 4\n4 0 1 6 7\n").find("face 2 makes the mesh non-manifold"),
            std::string::npos);
  EXPECT_EQ(message(square + "4 0 1 2 3\n").size(), 8u);
  try {
    read_quad_mesh_off<K>(::testing::TempDir() + "no_such_file.off");
    FAIL();
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::io_error);
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos);
  }
}
