// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_ASSEMBLY_SWEEP_REPORT_H
#define CGAL_SWEEP_MESHER_3_ASSEMBLY_SWEEP_REPORT_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <CGAL/Sweep_mesher_3/Solid_sweep_report.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Main
/// A surface that two parts of an assembly share, as `CGAL::make_assembly_sweep_mesh_3()` met it.
struct Assembly_interface_report
{
  std::size_t first_part = 0;  ///< 0-based position of one part in the input
  std::size_t second_part = 0; ///< the other part
  std::size_t triangles = 0;   ///< the triangles they share (after imprinting, if they were)
  std::size_t quadrilaterals = 0; ///< the mesh's quadrilaterals on it, each shared by one hexahedron of each part
  /// its role: "cap of both" (a whole cap of each), "cap imprinted on a cap" (a whole cap of one
  /// part, inside a cap of the other)
  std::string role;
  /// whether the two parts touched there without sharing triangles (triangulated one by one)
  /// and were imprinted (refined where they touch until they did)
  bool imprinted = false;
};

/// \ingroup PkgSweepMesher3Main
/// What `CGAL::make_assembly_sweep_mesh_3()` found, chose and did (named parameter `sweep_report`).
struct Assembly_sweep_report
{
  std::vector<Solid_sweep_report> parts;       ///< each part's sweep, in the input's order
  std::vector<std::size_t> meshing_order;      ///< the parts (0-based) in the order they were meshed
  std::vector<Assembly_interface_report> interfaces; ///< the shared surfaces
  std::vector<std::size_t> hexahedra_of_part;  ///< hexahedra of each part (block id = position + 1)
  /// nodes that two parts meshed apart made each on a curve they share without sharing a face
  /// (boxes diagonal to each other in an array), found to be one when a part between them took
  /// both neighbours' meshes: each counted once, and one node kept
  std::size_t nodes_made_twice = 0;
};

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_ASSEMBLY_SWEEP_REPORT_H
