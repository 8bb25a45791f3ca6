// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_SWEEP_ERROR_H
#define CGAL_SWEEP_MESHER_3_SWEEP_ERROR_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Errors
/// What went wrong, for callers that branch on the kind of failure.
enum class Error_code
{
  TOO_FEW_BOUNDARY_NODES,   ///< fewer than 3 boundary nodes
  COLLINEAR_BOUNDARY_UV,    ///< the cap boundary nodes are (nearly) collinear in uv
  DEGENERATE_LOOPS_3,       ///< the 3D loops do not determine an affine map
  LOOP_SIZE_MISMATCH,       ///< source and target (or level) loops differ in size
  LOOP_MISMATCH,            ///< a loop of the linking sides matches no cap boundary loop
  UNEQUAL_OPPOSITE_SIDES,   ///< opposite logical sides of a linking side differ in node count
  INVALID_LINKING_SIDE,     ///< the logical sides of a linking side do not meet at its corners
  TOO_FEW_LEVELS,           ///< fewer than one layer of hexahedra (m < 1)
  INVALID_SOURCE_MESH,      ///< the source cap mesh is not a valid quadrilateral mesh
  NON_FINITE_RESULT,        ///< a computed coordinate is not finite
  IO_ERROR,                 ///< a file could not be written
  FILE_NOT_FOUND,           ///< an input file does not exist
  UNREADABLE_FILE,          ///< an input file cannot be opened or parsed (or indexes a missing vertex)
  UNKNOWN_FORMAT,           ///< an input file's extension names no format that is read
  EMPTY_MESH,               ///< an input surface has no face
  NON_FINITE_COORDINATE,    ///< an input point has a NaN or infinite coordinate
  OPEN_BOUNDARY,            ///< an input surface has border edges: it is not closed
  NON_MANIFOLD,             ///< an input surface has edges with more than two faces or pinched vertices
  SELF_INTERSECTING,        ///< an input surface intersects itself
  DEGENERATE_FACES,         ///< an input surface has faces of zero area
  MULTIPLE_COMPONENTS,      ///< an input surface has more than one connected component
  NON_ORIENTABLE,           ///< an input surface cannot be oriented consistently
  NOT_SWEEPABLE,            ///< no pair of faces of the solid (or not the named pair) bounds a one-to-one sweep
  PARAMETERIZATION_FAILED,  ///< a face of the solid is not a disc (with holes) or annulus as its role needs, or no parameterizer mapped it one to one
  ODD_NUMBER_OF_BOUNDARY_NODES, ///< the boundary loops of a domain to mesh with quads have an odd total number of nodes
  PROJECTION_OUTSIDE_TARGET,    ///< a projected source node falls outside a target cap defined on a bounded domain
  FOLDED_TARGET_CAP,            ///< the projected target cap mesh folds and the target smoothing could not unfold it
  PARAMETER_OUTSIDE_DOMAIN,     ///< a surface was evaluated at a parameter outside its bounded domain
  ASSEMBLY_MISMATCH,            ///< the parts of an assembly do not fit together as conformal sweeps (overlap, unmatched or unsupported shared surfaces)
  CANCELLED,                    ///< the visitor asked to stop (`SweepMesherVisitor_3::stop_requested()`)
  MESH_TOO_LARGE                ///< the mesh would have more vertices than `Hexahedral_mesh_3::Index` can number
};

/// \ingroup PkgSweepMesher3Errors
/// The exception thrown on invalid or degenerate input; `what()` is a message a user can act on.
class Sweep_error : public std::runtime_error
{
public:
  Sweep_error(Error_code code, const std::string& message)
    : std::runtime_error(message), code_(code)
  {}
  Error_code code() const { return code_; }

private:
  Error_code code_;
};

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_SWEEP_ERROR_H
