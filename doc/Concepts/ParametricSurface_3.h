// SPDX-License-Identifier: GPL-3.0-or-later
// Documentation only: the concept ParametricSurface_3, in the form of CGAL's concept pages.

/*!
\ingroup PkgSweepMesher3Concepts
\brief A surface phi(u, v) on a parameter rectangle, with its first derivatives: the caps and
linking sides of a volume.

\cgalConcept

A parametric surface phi: [u_min, u_max] x [v_min, v_max] -> R^3 for a kernel `K`, a model of
`SweepTraits_3`: the caps of a sweep volume and its linking sides. The target cap's interior
nodes are phi_T(psi0(u_S)), eq. (15) of the paper: the surface is evaluated, never inverted.
phi must be injective on the trimmed domain (the paper's homeomorphism argument, Section 2);
check_surface_does_not_fold() refuses a cap whose normal du x dv reverses under its mesh, and
mesh_cap_unstructured() one whose du x dv vanishes at a loop node. A model is copied into the
volume (make_any_surface() captures it by value), so it must be copy-constructible.

A `Sweep_volume_3` holds its surfaces as `Function_surface_3` (one type for every model);
`make_any_surface<K>(s)` wraps any model. Co-ordinates are in the units of the volume: the
package has none of its own; angles (the u of `Cylinder_patch_3`, u and v of
`Sphere_patch_3`) are radians.

\cgalHasModel `Plane_patch_3`, `Bilinear_patch_3`, `Bezier_patch_3`, `Nurbs_patch_3` (exact with an exact `FT`)
\cgalHasModel `Cylinder_patch_3`, `Sphere_patch_3` (sin and cos: inexact)
\cgalHasModel `Function_surface_3` (a user's functions; central differences without derivatives)
\cgalHasModel `Triangle_mesh_surface_3` (a triangle mesh parameterized with CGAL, evaluated exactly)
*/
class ParametricSurface_3 {
public:
  /// The point phi(u, v).
  K::Point_3 operator()(const K::FT& u, const K::FT& v) const;
  /// The first derivative d phi / du at (u, v).
  K::Vector_3 du(const K::FT& u, const K::FT& v) const;
  /// The first derivative d phi / dv at (u, v).
  K::Vector_3 dv(const K::FT& u, const K::FT& v) const;
  /// The parameter rectangle on which phi is defined, by value or by const reference; the cap
  /// smoother clamps to it and `Function_surface_3` sizes its difference steps by it.
  Parameter_domain<K::FT> domain() const;
};
