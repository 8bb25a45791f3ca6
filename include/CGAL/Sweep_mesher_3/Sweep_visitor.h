// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_SWEEP_VISITOR_H
#define CGAL_SWEEP_MESHER_3_SWEEP_VISITOR_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <string>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Main
/// The visitor `CGAL::make_sweep_mesh_3()` uses when none is given: it reports nothing and
/// never stops the work. Derive from it to override only what you need.
/// \cgalModels `SweepMesherVisitor_3`
struct Default_sweep_visitor
{
  /// called after each stage with its name and a one-line summary of what it did
  void after_stage(const std::string& /*stage*/, const std::string& /*summary*/) {}
  /// asked after each stage; `true` stops the work (a `Sweep_error` with `Error_code::CANCELLED`)
  bool stop_requested() const { return false; }
  /// called during a long stage with the fraction of it done (see `SweepMesherVisitor_3`)
  void progress(const std::string& /*stage*/, double /*fraction*/) {}
};

namespace internal {

// `progress()` is optional in the concept: visitors written before it still compile.
template <class Visitor, class = void>
struct Has_progress : std::false_type
{};
template <class Visitor>
struct Has_progress<Visitor, std::void_t<decltype(std::declval<Visitor&>().progress(std::string(), 0.))>>
  : std::true_type
{};

template <class Visitor>
void report_progress(Visitor& visitor, const std::string& stage, double fraction)
{
  if constexpr(Has_progress<Visitor>::value) visitor.progress(stage, fraction);
}

} // namespace internal

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_SWEEP_VISITOR_H
