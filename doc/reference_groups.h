// SPDX-License-Identifier: GPL-3.0-or-later
// Documentation only: the groups of the reference manual.

/// \defgroup PkgSweepMesher3Concepts Concepts
/// The requirements on the types the package's templates take: `SweepTraits_3` (every CGAL
/// kernel) and `ParametricSurface_3` (the caps and the linking sides).

/// \defgroup PkgSweepMesher3Sweep The sweep
/// The one call that runs steps 2 to 5, sweep(), its result, and assemblies of volumes.

/// \defgroup PkgSweepMesher3Steps The steps
/// Each step of the paper as a function of plain inputs and outputs.

/// \defgroup PkgSweepMesher3Quality Quality and boundary
/// The Verdict measures, the quality report and the boundary test.
