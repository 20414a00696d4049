// SPDX-License-Identifier: GPL-3.0-or-later
// Documentation only: the concept SweepTraits_3, in the form of CGAL's concept pages.

/*!
\ingroup PkgSweepMesher3Concepts
\cgalConcept

The geometric traits of the package: the types and predicates every public entry point
(sweep(), Assembly_3, project_cap_mesh(), mesh_linking_sides(), quality_report(), the smoothers)
takes as its template parameter `Kernel`, and whose object the named parameter `geom_traits`
passes. Every CGAL kernel is a model: the tests run the pipeline with
`Exact_predicates_inexact_constructions_kernel`, `Exact_predicates_exact_constructions_kernel`,
`Simple_cartesian<double>` and `Simple_cartesian<Exact_rational>`. With an exact `FT` and
polynomial surfaces the whole pipeline is exact, and the tests say so with `==`.

check_sweep_traits_3<GeomTraits>() stops the compilation at the first member a class lacks,
with one message that names it (for example "SweepTraits_3: the traits class has no functor
type Orientation_3").

The point and vector types are those of a CGAL kernel: the package also calls the free
functions of that kernel on them (`CGAL::squared_distance`, `CGAL::midpoint`, arithmetic).

\cgalHasModel All models of CGAL's `Kernel` concept.
*/
class SweepTraits_3 {
public:
  /// \name Types
  /// @{

  /// The number type: a model of `FieldNumberType`. Exact (`Is_exact` true in
  /// `CGAL::Algebraic_structure_traits<FT>`) or not: the least-squares fits solve their
  /// small systems by Gaussian elimination with partial pivoting over `FT`, exactly when `FT` is exact.
  typedef unspecified_type FT;
  /// A point in a parameter plane, (u,v) or (s,t); constructible from two `FT`.
  typedef unspecified_type Point_2;
  /// A point in space; constructible from three `FT`.
  typedef unspecified_type Point_3;
  /// A vector in a parameter plane.
  typedef unspecified_type Vector_2;
  /// A vector in space: the first derivatives of a `ParametricSurface_3`.
  typedef unspecified_type Vector_3;
  /// A model of `Kernel::Orientation_2`: the fold rule of quads in the parameter planes.
  typedef unspecified_type Orientation_2;
  /// A model of `Kernel::Orientation_3`: the orientation of the hexes and the inversion test.
  typedef unspecified_type Orientation_3;
  /// @}

  /// \name Operations
  /// @{
  Orientation_2 orientation_2_object() const;
  Orientation_3 orientation_3_object() const;
  /// @}
};
