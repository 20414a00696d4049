// SPDX-License-Identifier: GPL-3.0-or-later
// The CGAL headers whose text holds "Handle(", which OpenCASCADE defines as a macro: read
// first, they are safe from it. Every CAD header includes this before any OpenCASCADE header;
// a program that includes other CGAL headers after OpenCASCADE's may need the same care.
#ifndef SWEEP_MESHER_3_CAD_INTERNAL_BEFORE_OPENCASCADE_H
#define SWEEP_MESHER_3_CAD_INTERNAL_BEFORE_OPENCASCADE_H

#include <CGAL/Handle.h>
#include <CGAL/Lazy.h>

#endif
