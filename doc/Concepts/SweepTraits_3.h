// SPDX-License-Identifier: GPL-3.0-or-later
// Documentation only: the concept SweepTraits_3, in the form of CGAL's concept pages.

/*!
\ingroup PkgSweepMesher3Concepts
\brief The geometric traits of every entry point: kernel types and orientation predicates; every
CGAL kernel is a model.

\cgalConcept

The geometric traits of the package: the types and predicates that sweep(), Assembly_3,
project_cap_mesh(), mesh_linking_sides(), quality_report(), the smoothers and the surfaces take
as their template parameter `Kernel`. The functions that call a predicate (sweep(),
Assembly_3::mesh(), mesh_linking_sides(), quality_report(), smooth_hex_mesh()) take the traits
object through the named parameter `geom_traits`, `Kernel()` by default. Every CGAL kernel is
a model: the tests run sweep() with `Exact_predicates_inexact_constructions_kernel` and
`Exact_predicates_exact_constructions_kernel`, and the steps (the least-squares fits, the
projection, the cap meshes, the surfaces, the loop checks) with `Simple_cartesian<double>` and
`Simple_cartesian<Exact_rational>` as well. With an exact `FT` and polynomial surfaces the
steps are exact, and the tests say so with `==`.

check_sweep_traits_3<GeomTraits>() stops the compilation at the first member a class lacks,
with one message that names it (for example "SweepTraits_3: the traits class has no functor
type Orientation_3"); is_sweep_traits_3<GeomTraits> says whether all are there.

Beyond the members below, the package uses the types as those of a CGAL kernel: it
default-constructs the traits, constructs `FT` from `int` and `double` and converts it with
`CGAL::to_double` and `CGAL::to_interval`, compares numbers with `CGAL::sign` and
`CGAL::compare`, does arithmetic on points and vectors (`Point_3 - Point_3`, `FT * Vector_3`),
calls the kernel's global functions on them (`CGAL::squared_distance`, `CGAL::midpoint`,
`CGAL::cross_product`), and stores `Point_3` in a `CGAL::Surface_mesh` (Quad_mesh).

\cgalHasModel All models of CGAL's `Kernel` concept.
*/
class SweepTraits_3 {
public:
  /// \name Types
  /// @{

  /// The number type: a model of `FieldNumberType`. Exact (`Is_exact` true in
  /// `CGAL::Algebraic_structure_traits<FT>`) or not: the least-squares fits solve their
  /// small systems (eq. (13) and (23)) by Gaussian elimination with partial pivoting over `FT`,
  /// exactly when `FT` is exact; levels run on one thread then.
  typedef unspecified_type FT;
  /// A point in a parameter plane, (u,v) or (s,t); constructible from two `FT`.
  typedef unspecified_type Point_2;
  /// A point in space; constructible from three `FT`.
  typedef unspecified_type Point_3;
  /// A vector in a parameter plane.
  typedef unspecified_type Vector_2;
  /// A vector in space: the first derivatives of a `ParametricSurface_3`.
  typedef unspecified_type Vector_3;
  /// A model of `Kernel::Orientation_2`, called as `orientation(p, q, r)` on three `Point_2`:
  /// the fold rule of quads in the parameter planes (count_folded_quads_uv(), the linking sides).
  typedef unspecified_type Orientation_2;
  /// A model of `Kernel::Orientation_3`, called as `orientation(p, q, r, s)` on four `Point_3`:
  /// the orientation of the hexes and the inversion test of quality_report().
  typedef unspecified_type Orientation_3;
  /// @}

  /// \name Operations
  /// @{
  /// The `Orientation_2` functor.
  Orientation_2 orientation_2_object() const;
  /// The `Orientation_3` functor.
  Orientation_3 orientation_3_object() const;
  /// @}
};
