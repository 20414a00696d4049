// SPDX-License-Identifier: GPL-3.0-or-later
// Documentation only: the groups of the reference manual.

/// \namespace Sweep_mesher_3
/// The package: hexahedral meshes of sweepable volumes by mesh projection between parametric
/// surfaces (Roca, Sarrate and Huerta). Details that users never name live in
/// `Sweep_mesher_3::internal`; the named parameters' free functions in
/// `Sweep_mesher_3::parameters`.

/// \defgroup PkgSweepMesher3Concepts Concepts
/// The requirements on the types the package's templates take: `SweepTraits_3` (every CGAL
/// kernel) and `ParametricSurface_3` (the caps and the linking sides), and the compile-time
/// check of the first.

/// \defgroup PkgSweepMesher3Volumes Describing a volume
/// The input of a sweep, `Sweep_volume_3`: two caps (surfaces with corresponding (u,v) loops),
/// the linking sides and the levels; built by hand, from a profile swept along a path
/// (`Profile_sweep_3`) or between two triangulated caps (make_cap_to_cap_volume()). Lengths
/// are in the user's own units; angles in C++ are radians (the JSON case files take degrees).

/// \defgroup PkgSweepMesher3Surfaces Surfaces and paths
/// The models of `ParametricSurface_3` (planes, bilinear, Bézier and NURBS patches, cylinders,
/// spheres, a user's functions, triangle meshes), and the paths, frames and planar profiles of
/// profile sweeps (in double precision, `Path_kernel`).

/// \defgroup PkgSweepMesher3Sweep The sweep
/// The one call that runs steps 2 to 5, sweep(), its options, its result and its statistics;
/// assemblies of volumes meshed into one conforming mesh; the exception every step throws.

/// \defgroup PkgSweepMesher3Steps The steps
/// Each step of the paper as a function of plain inputs and outputs: the source cap mesh
/// (step 1), the target cap by projection (step 2, eq. (4)-(15)), the linking sides (step 3,
/// Section 3), the least-squares affine maps of the levels (step 4, eq. (16)-(26)), and the
/// corrections around them (residual correction, smoothing).

/// \defgroup PkgSweepMesher3Meshes Meshes
/// The quad meshes of the caps (`Quad_mesh`, a `CGAL::Surface_mesh` with a (u,v) map), the
/// hexahedral mesh a sweep produces (`Hex_mesh`) with its named boundary groups, one level of
/// it as a quad surface, and CGAL's `Linear_cell_complex` built from it.

/// \defgroup PkgSweepMesher3Quality Quality and boundary
/// The Verdict measures, the quality report and the boundary test.

/// \defgroup PkgSweepMesher3IO Input and output
/// The writers of hexahedral meshes (VTK XML and legacy, Gmsh, Medit, Abaqus/CalculiX,
/// Exodus II) and of quad surfaces, and the readers of quad and triangle meshes. Writers check
/// everything first and write to a temporary that is renamed at the end: a failure leaves no
/// file behind.

/// \defgroup PkgSweepMesher3NamedParameters Named parameters
/// CGAL-style named parameters: `parameters::edge_nodes(Edge_nodes::equidistant).threads(2)`.
/// Each function's reference lists the parameters it reads, with their types and defaults; a
/// parameter a function does not read is ignored, as in CGAL.
