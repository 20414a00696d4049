// SPDX-License-Identifier: GPL-3.0-or-later
// The library Sweep_mesher_3::precompiled: the pipeline's instances for CGAL::Epick (see
// include/Sweep_mesher_3/precompiled.h).
#include <Sweep_mesher_3/precompiled.h>

SWEEP_MESHER_3_PRECOMPILED_INSTANCES(, CGAL::Epick)
