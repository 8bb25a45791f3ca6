// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_PARAMETERS_H
#define CGAL_SWEEP_MESHER_3_PARAMETERS_H

#include <CGAL/license/Sweep_mesher_3.h>

// The named parameters of `CGAL::make_sweep_mesh_3()`. CGAL 5.5's list of named parameters is
// closed (it is generated inside CGAL), so the package's own ones are tags of its own carried by
// a class derived from `CGAL::Named_function_parameters`: `get_parameter()` and
// `choose_parameter()` read them as they read CGAL's.

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Sweep_3 {
namespace internal_np {

enum element_size_t { element_size };
enum local_element_sizes_t { local_element_sizes };
enum size_grading_t { size_grading };
enum number_of_layers_t { number_of_layers };
enum sharp_edge_angle_t { sharp_edge_angle };
enum source_near_t { source_near };
enum target_near_t { target_near };
enum target_smoothing_t { target_smoothing };
enum loop_misfit_correction_t { loop_misfit_correction };
enum band_correspondence_t { band_correspondence };
enum mesh_optimization_t { mesh_optimization };
enum sweep_report_t { sweep_report };
enum validate_input_t { validate_input };

} // namespace internal_np

/// \ingroup PkgSweepMesher3Main
/// A chain of named parameters of `CGAL::make_sweep_mesh_3()`: a
/// `CGAL::Named_function_parameters` that also chains the package's own parameters. Start a
/// chain with one of the package's functions (`CGAL::parameters::element_size()`...); CGAL's
/// `vertex_point_map()`, `geom_traits()` and `visitor()` may follow anywhere in it. A chain of
/// CGAL's parameters only is accepted too.
template <class T, class Tag, class Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_parameters;

  /// a first parameter of a chain
  explicit Named_parameters(const T& value) : Cgal_parameters(value) {}
  /// a parameter added in front of the chain `before`
  Named_parameters(const T& value, const Base& before) : Cgal_parameters(value, before) {}

#define CGAL_SWEEP_3_CHAINED_PARAMETER(TAG, NAME)                                                              \
  template <class K>                                                                                       \
  Named_parameters<K, TAG, Named_parameters> NAME(const K& value) const                                    \
  {                                                                                                        \
    return Named_parameters<K, TAG, Named_parameters>(value, *this);                                       \
  }
  /// \name Chaining
  /// Each adds one parameter; see `CGAL::make_sweep_mesh_3()` for their meaning.
  /// @{
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::element_size_t, element_size)
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::local_element_sizes_t, local_element_sizes)
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::size_grading_t, size_grading)
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::number_of_layers_t, number_of_layers)
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::sharp_edge_angle_t, sharp_edge_angle)
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::source_near_t, source_near)
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::target_near_t, target_near)
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::target_smoothing_t, target_smoothing)
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::loop_misfit_correction_t, loop_misfit_correction)
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::band_correspondence_t, band_correspondence)
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::mesh_optimization_t, mesh_optimization)
  CGAL_SWEEP_3_CHAINED_PARAMETER(internal_np::validate_input_t, validate_input)
  CGAL_SWEEP_3_CHAINED_PARAMETER(CGAL::internal_np::vertex_point_t, vertex_point_map)
  CGAL_SWEEP_3_CHAINED_PARAMETER(CGAL::internal_np::geom_traits_t, geom_traits)
  CGAL_SWEEP_3_CHAINED_PARAMETER(CGAL::internal_np::visitor_t, visitor)
  /// the report to fill (kept by address: it must outlive the call)
  template <class Report>
  Named_parameters<Report*, internal_np::sweep_report_t, Named_parameters> sweep_report(Report& report) const
  {
    return Named_parameters<Report*, internal_np::sweep_report_t, Named_parameters>(&report, *this);
  }
  /// @}
#undef CGAL_SWEEP_3_CHAINED_PARAMETER
};

} // namespace Sweep_3

namespace parameters {

#define CGAL_SWEEP_3_FIRST_PARAMETER(TAG, NAME)                                                                \
  template <class K>                                                                                       \
  Sweep_3::Named_parameters<K, Sweep_3::internal_np::TAG> NAME(const K& value)                             \
  {                                                                                                        \
    return Sweep_3::Named_parameters<K, Sweep_3::internal_np::TAG>(value);                                 \
  }
/// \ingroup PkgSweepMesher3Main
/// \name Named parameters of the package
/// Each starts a chain (`Sweep_3::Named_parameters`); see `CGAL::make_sweep_mesh_3()`.
/// @{
CGAL_SWEEP_3_FIRST_PARAMETER(element_size_t, element_size)
CGAL_SWEEP_3_FIRST_PARAMETER(local_element_sizes_t, local_element_sizes)
CGAL_SWEEP_3_FIRST_PARAMETER(size_grading_t, size_grading)
CGAL_SWEEP_3_FIRST_PARAMETER(number_of_layers_t, number_of_layers)
CGAL_SWEEP_3_FIRST_PARAMETER(sharp_edge_angle_t, sharp_edge_angle)
CGAL_SWEEP_3_FIRST_PARAMETER(source_near_t, source_near)
CGAL_SWEEP_3_FIRST_PARAMETER(target_near_t, target_near)
CGAL_SWEEP_3_FIRST_PARAMETER(target_smoothing_t, target_smoothing)
CGAL_SWEEP_3_FIRST_PARAMETER(loop_misfit_correction_t, loop_misfit_correction)
CGAL_SWEEP_3_FIRST_PARAMETER(band_correspondence_t, band_correspondence)
CGAL_SWEEP_3_FIRST_PARAMETER(mesh_optimization_t, mesh_optimization)
CGAL_SWEEP_3_FIRST_PARAMETER(validate_input_t, validate_input)
/// the report to fill (kept by address: it must outlive the call)
template <class Report>
Sweep_3::Named_parameters<Report*, Sweep_3::internal_np::sweep_report_t> sweep_report(Report& report)
{
  return Sweep_3::Named_parameters<Report*, Sweep_3::internal_np::sweep_report_t>(&report);
}
/// @}
#undef CGAL_SWEEP_3_FIRST_PARAMETER

} // namespace parameters
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_PARAMETERS_H
