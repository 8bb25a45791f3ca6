// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_SWEEP_FIT_REPORTS_H
#define CGAL_SWEEP_MESHER_3_SWEEP_FIT_REPORTS_H

#include <CGAL/license/Sweep_mesher_3.h>

// How the least-squares fits of the sweep went, as `CGAL::Sweep_mesher_3` reports them.

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Main
/// How the least-squares map \f$ \psi_0 \f$ between the caps' parameter spaces (eq.\ 14) fitted.
struct Parametric_map_fit
{
  double reciprocal_condition = 1; ///< of the normal matrix N of eq. (13); small: the fit is ill-conditioned
  double rms_residual = 0;         ///< root mean square of the misfit of eq. (9); 0 when the caps are affine images
};

/// \ingroup PkgSweepMesher3Main
/// How each inner level was computed.
struct Level_fit_report
{
  double source_reciprocal_condition = 0; ///< of the fit from the source loops
  double target_reciprocal_condition = 0; ///< of the fit from the target loops
  double source_rms_residual = 0;
  double target_rms_residual = 0;
  /// The reciprocal conditions are below the threshold, and the residual infinite, for a fit
  /// that was singular and not used.
  /// Weight of the target-side map: k/m (eq. 27), or 0 or 1 when the other side's fit
  /// was degenerate and the level relies on one cap alone.
  double target_weight = 0;
  /// Both affine fits were singular and the level used least-squares similarities from both
  /// caps instead (`fit_level_similarity_map()`), blended by k/m.
  bool similarity_fallback = false;
  /// The largest distance between a loop node of the level and the blended map's image of its
  /// cap nodes (the misfit that `Boundary_residual_correction` spreads inside, when given).
  double max_loop_misfit = 0;
};

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_SWEEP_FIT_REPORTS_H
