/*!
\ingroup PkgSweepMesher3Concepts
\cgalConcept

The concept `SweepMesherTraits_3` describes the geometric types and functors that
`CGAL::Sweep_mesher_3` and the stages in `CGAL::Sweep_3` need: two- and three-dimensional
points, their construction from coordinates and access to their coordinates.

The algorithm reads every point into double precision (with `CGAL::to_double()` on the
coordinates), computes its least-squares fits in double precision, and constructs the points
of the result from doubles. It performs no predicate and no other construction: the kernel
only fixes the types that go in and come out.

\cgalHasModelsBegin
\cgalHasModels{Any \cgal kernel (for instance `CGAL::Exact_predicates_inexact_constructions_kernel` or `CGAL::Simple_cartesian<double>`)}
\cgalHasModelsEnd

Additional requirements of some components:
- `CGAL::Sweep_3::Plane_surface_3<Traits>` also needs `Vector_3`, `Construct_scaled_vector_3`,
  `Construct_sum_of_vectors_3` and `Construct_translated_point_3`, with their `*_object()`
  accessors (every \cgal kernel has them).
- The quality functions (`CGAL::Sweep_3::hexahedron_scaled_jacobian()` and the others) use only
  `Compute_x_3`, `Compute_y_3` and `Compute_z_3`; their traits default to the kernel of the
  point type.
- The writers in `CGAL::Sweep_3::IO` read the coordinates of a `Point_3` with its member
  functions `x()`, `y()` and `z()`, converted by `CGAL::to_double()`.

\sa `ParametricSurface_3`
*/
class SweepMesherTraits_3
{
public:
  /// \name Types
  /// @{

  /*!
  The number type of the coordinates. It must be constructible from `double`, and
  `CGAL::to_double()` must accept it.
  */
  typedef unspecified_type FT;

  /*!
  A point of a parameter space (the `uv` of a surface node).
  */
  typedef unspecified_type Point_2;

  /*!
  A point of the physical space. It must be default constructible, copy constructible and
  copy assignable: the layers of the mesh are stored in a `std::vector<Point_3>`.
  */
  typedef unspecified_type Point_3;

  /*!
  A function object with the operator `Point_2 operator()(const FT& x, const FT& y)`
  returning the point \f$ (x, y) \f$.
  */
  typedef unspecified_type Construct_point_2;

  /*!
  A function object with the operator
  `Point_3 operator()(const FT& x, const FT& y, const FT& z)` returning the point
  \f$ (x, y, z) \f$.
  */
  typedef unspecified_type Construct_point_3;

  /*!
  A function object with the operator `FT operator()(const Point_2& p)` returning the first
  coordinate of `p`.
  */
  typedef unspecified_type Compute_x_2;

  /*!
  A function object with the operator `FT operator()(const Point_2& p)` returning the second
  coordinate of `p`.
  */
  typedef unspecified_type Compute_y_2;

  /*!
  A function object with the operator `FT operator()(const Point_3& p)` returning the first
  coordinate of `p`.
  */
  typedef unspecified_type Compute_x_3;

  /*!
  A function object with the operator `FT operator()(const Point_3& p)` returning the second
  coordinate of `p`.
  */
  typedef unspecified_type Compute_y_3;

  /*!
  A function object with the operator `FT operator()(const Point_3& p)` returning the third
  coordinate of `p`.
  */
  typedef unspecified_type Compute_z_3;

  /// @}

  /// \name Creation
  /// The traits class must be copy constructible; `CGAL::Sweep_mesher_3` stores a copy.
  /// It must be default constructible when the mesher is constructed without a traits object.
  /// @{

  /*!
  Default constructor.
  */
  SweepMesherTraits_3();

  /*!
  Copy constructor.
  */
  SweepMesherTraits_3(const SweepMesherTraits_3& other);

  /// @}

  /// \name Operations
  /// @{

  /*!
  returns a function object constructing a `Point_2`.
  */
  Construct_point_2 construct_point_2_object() const;

  /*!
  returns a function object constructing a `Point_3`.
  */
  Construct_point_3 construct_point_3_object() const;

  /*!
  returns a function object returning the first coordinate of a `Point_2`.
  */
  Compute_x_2 compute_x_2_object() const;

  /*!
  returns a function object returning the second coordinate of a `Point_2`.
  */
  Compute_y_2 compute_y_2_object() const;

  /*!
  returns a function object returning the first coordinate of a `Point_3`.
  */
  Compute_x_3 compute_x_3_object() const;

  /*!
  returns a function object returning the second coordinate of a `Point_3`.
  */
  Compute_y_3 compute_y_3_object() const;

  /*!
  returns a function object returning the third coordinate of a `Point_3`.
  */
  Compute_z_3 compute_z_3_object() const;

  /// @}
};
