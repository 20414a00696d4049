// SPDX-License-Identifier: GPL-3.0-or-later
// The whole package, and the declarations of what the library Sweep_mesher_3::precompiled
// holds compiled for Epick and Epeck: a program that includes this header and links that
// library compiles the pipeline in none of its own translation units. The header-only package
// needs neither.
#ifndef SWEEP_MESHER_3_PRECOMPILED_H
#define SWEEP_MESHER_3_PRECOMPILED_H

#include <Sweep_mesher_3/Assembly_3.h>
#include <Sweep_mesher_3/Cap_to_cap_volume_3.h>
#include <Sweep_mesher_3/Linear_cell_complex_builder.h>
#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/boundary_check.h>
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <Sweep_mesher_3/project_cap_mesh.h>
#include <Sweep_mesher_3/quality.h>
#include <Sweep_mesher_3/smoothing.h>
#include <Sweep_mesher_3/stream_sweep.h>
#include <Sweep_mesher_3/sweep.h>
#include <Sweep_mesher_3/surfaces/Function_surface_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

/// X(extern) declares, X() defines (in src/precompiled_*.cpp), the instances for kernel K that
/// the library Sweep_mesher_3::precompiled holds: sweep()'s pipeline, stream_sweep()'s,
/// Assembly_3::mesh(), the quality report, the boundary test, the unstructured cap mesher and
/// make_sweep_volume().
#define SWEEP_MESHER_3_PRECOMPILED_INSTANCES(EXTERN, K)                                                        \
  EXTERN template ::Sweep_mesher_3::Sweep_result<K>                                                            \
  Sweep_mesher_3::internal::run_sweep<K, ::Sweep_mesher_3::Default_sparse_solver>(                             \
      const ::Sweep_mesher_3::Sweep_volume_3<K>&, const ::Sweep_mesher_3::Quad_mesh<K>&,                       \
      const ::Sweep_mesher_3::internal::Sweep_settings&, const K&, const ::Sweep_mesher_3::Default_sparse_solver&); \
  EXTERN template ::Sweep_mesher_3::Streamed_sweep                                                             \
  Sweep_mesher_3::internal::run_stream_sweep<K, ::Sweep_mesher_3::Default_sparse_solver>(                      \
      const ::Sweep_mesher_3::Sweep_volume_3<K>&, const ::Sweep_mesher_3::Quad_mesh<K>&, const std::string&,   \
      const ::Sweep_mesher_3::internal::Sweep_settings&, const K&, const ::Sweep_mesher_3::Default_sparse_solver&); \
  EXTERN template ::Sweep_mesher_3::Assembly_result<K>                                                         \
  Sweep_mesher_3::Assembly_3<K>::mesh_with<::Sweep_mesher_3::Default_sparse_solver>(                           \
      const ::Sweep_mesher_3::internal::Sweep_settings&, const K&, const ::Sweep_mesher_3::Default_sparse_solver&) const; \
  EXTERN template ::Sweep_mesher_3::Quality_report Sweep_mesher_3::quality_report<K, ::Sweep_mesher_3::No_parameters>( \
      const ::Sweep_mesher_3::Hex_mesh<K::Point_3>&, const ::Sweep_mesher_3::No_parameters&);                 \
  EXTERN template ::Sweep_mesher_3::Boundary_check Sweep_mesher_3::check_boundary<K::Point_3>(                 \
      const ::Sweep_mesher_3::Hex_mesh<K::Point_3>&, const std::vector<::Sweep_mesher_3::Hex_face>&);          \
  EXTERN template ::Sweep_mesher_3::Quad_mesh<K>                                                               \
  Sweep_mesher_3::mesh_cap_unstructured<K, ::Sweep_mesher_3::Function_surface_3<K>>(                           \
      const ::Sweep_mesher_3::Function_surface_3<K>&, const std::vector<std::vector<K::Point_2>>&, double,     \
      const std::vector<std::vector<K::Point_2>>&);                                                            \
  EXTERN template ::Sweep_mesher_3::Sweep_volume_3<K> Sweep_mesher_3::make_sweep_volume<K>(                    \
      std::shared_ptr<const ::Sweep_mesher_3::Profile_sweep_map>);

SWEEP_MESHER_3_PRECOMPILED_INSTANCES(extern, CGAL::Epick)
SWEEP_MESHER_3_PRECOMPILED_INSTANCES(extern, CGAL::Epeck)

#endif
