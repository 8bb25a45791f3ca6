/*!
\ingroup PkgSweepMesher3Concepts
\cgalConcept

The concept `ParametricSurface_3` describes a surface given by a parameterization
\f$ \varphi : V \subset \mathbb{R}^2 \to \mathbb{R}^3 \f$, the map the paper calls
\f$ \varphi_S \f$, \f$ \varphi_T \f$ (caps) or the parameterization of a linking side. It is
the only geometric query the algorithm makes of a surface: it never inverts
\f$ \varphi \f$, never projects a point onto the surface and never solves for a root; the
parameters of the nodes are given (cap boundary loops, side boundaries) or computed in the
parameter space (eq. 14 of the paper for the target cap, transfinite interpolation for the
sides).

`CGAL::Sweep_mesher_3` uses a model for the target cap (`TargetSurface`) and one for the
linking sides (`SideSurface`); the source cap is given as a mesh that already carries its
parameters, so it needs no model. `point()` is evaluated at
- the target parameter \f$ \psi_0(u_S) \f$ of every interior source node and at the given
  parameters of the target boundary loops (target cap);
- every node of the transfinite interpolation grid (linking sides).

It must return finite points there; a non-finite point makes the mesher throw
`CGAL::Sweep_3::Sweep_error` with `CGAL::Sweep_3::Error_code::NON_FINITE_RESULT`.

A surface defined on a bounded domain (a triangulated cap, whose parameters cover a disc)
says where it is defined with the optional operation `point_if_in_domain()`: the projected
target nodes whose parameter falls outside are then smoothed back in (or refused with
`CGAL::Sweep_3::Error_code::PROJECTION_OUTSIDE_TARGET`), and `point()` is only called inside.
A model without it is taken to be defined on the whole plane. No exception is used to say
that a parameter is outside the domain.

A model must be copy constructible: the mesher and `CGAL::Sweep_3::Linking_side` store copies.
`Point_2` must be the `Point_2` type of the traits class (a model of `SweepMesherTraits_3`)
and `Point_3` its `Point_3` type.

\cgalHasModelsBegin
\cgalHasModels{`CGAL::Sweep_3::Function_surface_3`}
\cgalHasModels{`CGAL::Sweep_3::Plane_surface_3`}
\cgalHasModels{`CGAL::Sweep_3::Triangle_patch_surface_3`}
\cgalHasModelsEnd

\sa `SweepMesherTraits_3`
*/
class ParametricSurface_3
{
public:
  /// \name Types
  /// @{

  /*!
  The type of a point of the parameter space, \f$ (u, v) \f$.
  */
  typedef unspecified_type Point_2;

  /*!
  The type of a point of the surface.
  */
  typedef unspecified_type Point_3;

  /// @}

  /// \name Operations
  /// @{

  /*!
  returns \f$ \varphi(uv) \f$, the point of the surface with parameter `uv`.
  */
  Point_3 point(const Point_2& uv) const;

  /*!
  optional: returns \f$ \varphi(uv) \f$ when `uv` is in the domain, and an empty optional
  otherwise. Only models on a bounded domain provide it.
  */
  std::optional<Point_3> point_if_in_domain(const Point_2& uv) const;

  /// @}
};
