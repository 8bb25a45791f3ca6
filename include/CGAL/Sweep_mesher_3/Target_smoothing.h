// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_TARGET_SMOOTHING_H
#define CGAL_SWEEP_MESHER_3_TARGET_SMOOTHING_H

#include <CGAL/license/Sweep_mesher_3.h>

// The target smoothing's policy and what it did (named parameter `target_smoothing`,
// `Solid_sweep_report::target_smoothing`).

#include <cstddef>
#include <string>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Main
/// When the target cap mesh is smoothed after its projection.
enum class Target_smoothing
{
  NEVER,       ///< keep the projection of eq.\ (15); folds and nodes outside the target are errors
  WHEN_NEEDED, ///< smooth when a projected quad folds (or is worse than the threshold) or a node leaves the target
  ALWAYS       ///< always smooth the target's interior nodes
};

/// \ingroup PkgSweepMesher3Main
/// The method whose target cap mesh the target smoothing kept.
enum class Target_smoothing_method
{
  NONE,                 ///< not smoothed: the projection of eq.\ (14) as it is
  LAPLACIAN_UNTANGLING, ///< the first try: the projection, its folded region moved to its neighbours' means, then the guarded smoother
  HARMONIC_MAP,         ///< the fallback: the harmonic map of the source mesh onto the target boundary, then the guarded smoother
  OPTIMIZATION_UNTANGLING ///< the fallback: the harmonic map untangled by Knupp's optimization, then the guarded smoother
};

/// \ingroup PkgSweepMesher3Main
/// What the target smoothing found and did; qualities are scaled Jacobians of the quads in the
/// target's parameter space (the minimum sine of the corner angles, 1 for a rectangle).
struct Target_smoothing_report
{
  bool smoothed = false;                ///< whether the interior nodes were moved
  std::size_t folded_before = 0;        ///< projected quads with a non-positive scaled Jacobian in uv
  std::size_t outside_before = 0;       ///< projected nodes outside the target cap
  double min_before = 0, min_after = 0; ///< worst quad in uv before and after (the same if not smoothed)
  std::size_t untangling_passes = 0;    ///< Laplacian passes spent removing folds
  std::size_t folded_after = 0;         ///< quads still folded after smoothing (then the sweep fails)
  /// the method whose mesh was kept; when folds remain, the one that left the fewest
  Target_smoothing_method method = Target_smoothing_method::NONE;
  /// quads the first try (Laplacian untangling and the guarded smoother) left folded: the
  /// fallback runs when there are any
  std::size_t folded_after_first_try = 0;
  /// quads the fallback's harmonic map folds, before Knupp's untangling (0 if the fallback did not run)
  std::size_t folded_after_harmonic_map = 0;
  /// Gauss-Seidel sweeps of Knupp's untangling (0 if it did not run)
  std::size_t optimization_sweeps = 0;
  /// when `folded_after > 0`: why the target cannot be meshed without folds, in words a user can act on
  std::string failure_reason;
};

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_TARGET_SMOOTHING_H
