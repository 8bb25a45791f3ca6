// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_HEXAHEDRAL_MESH_3_H
#define CGAL_SWEEP_MESHER_3_HEXAHEDRAL_MESH_3_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep_3 {

/// \ingroup PkgSweepMesher3Quality
/// Where a boundary quadrilateral of a swept mesh lies.
enum class Boundary_tag : unsigned char
{
  SOURCE_CAP = 1,   ///< on the source cap (level 0)
  TARGET_CAP = 2,   ///< on the target cap (level m)
  LINKING_SIDE = 3  ///< on a linking side
};

/// \ingroup PkgSweepMesher3Quality
/// The integer type of the vertex indices of `Hexahedral_mesh_3`: 32 bits, or 64 bits when the
/// macro `CGAL_SWEEP_MESHER_3_64_BIT_INDICES` is defined before any header of the package.
#ifdef CGAL_SWEEP_MESHER_3_64_BIT_INDICES
typedef std::uint64_t Hexahedral_mesh_index;
#else
typedef std::uint32_t Hexahedral_mesh_index;
#endif

/// \ingroup PkgSweepMesher3Quality
/// An all-hexahedral mesh: points, 8-node cells and tagged boundary quadrilaterals.
///
/// Cells use the VTK_HEXAHEDRON node order: nodes 0-3 are the bottom face, ordered so that
/// its right-hand normal points into the cell, and node `i+4` lies above node `i`.
/// Boundary quadrilaterals are ordered so that their right-hand normal points out of the mesh.
///
/// Vertex indices are 32-bit unsigned integers (`Index`, `Hexahedral_mesh_index`): the cells,
/// most of a large mesh's memory, take half of what `std::size_t` indices take. A mesh of more
/// vertices than `max_number_of_vertices()` (2^32 - 1) is refused with
/// `Error_code::MESH_TOO_LARGE`, unless `CGAL_SWEEP_MESHER_3_64_BIT_INDICES` is defined.
template <class Point_3_>
class Hexahedral_mesh_3
{
public:
  typedef Point_3_ Point_3;
  typedef Hexahedral_mesh_index Index;
  typedef std::array<Index, 8> Hexahedron;

  /// The largest number of vertices `Index` can number.
  static constexpr std::size_t max_number_of_vertices() { return std::size_t(std::numeric_limits<Index>::max()); }

  struct Boundary_quad
  {
    std::array<Index, 4> vertices; ///< outward oriented
    Boundary_tag tag;
    std::size_t patch;      ///< linking side index for sides, 0 for the caps
    std::size_t hexahedron; ///< the cell this face belongs to
  };

  std::vector<Point_3>& points() { return points_; }
  const std::vector<Point_3>& points() const { return points_; }
  std::vector<Hexahedron>& hexahedra() { return hexahedra_; }
  const std::vector<Hexahedron>& hexahedra() const { return hexahedra_; }
  std::vector<Boundary_quad>& boundary_quads() { return boundary_quads_; }
  const std::vector<Boundary_quad>& boundary_quads() const { return boundary_quads_; }

  std::size_t number_of_vertices() const { return points_.size(); }
  std::size_t number_of_hexahedra() const { return hexahedra_.size(); }

  const Point_3& point(std::size_t v) const { return points_[v]; }

  /// The block (1-based: the part's position in an assembly) of each hexahedron; empty for a
  /// mesh of one solid, which is block 1 throughout. The writers write it (`BlockId` in VTU, a
  /// physical volume per block in MSH, the hexahedron reference in MEDIT).
  std::vector<std::size_t>& block_ids() { return block_ids_; }
  const std::vector<std::size_t>& block_ids() const { return block_ids_; }
  std::size_t block_id(std::size_t hexahedron) const { return block_ids_.empty() ? 1 : block_ids_[hexahedron]; }
  std::size_t number_of_blocks() const
  {
    std::size_t blocks = 1;
    for(std::size_t b : block_ids_) blocks = b > blocks ? b : blocks;
    return blocks;
  }

  void clear()
  {
    points_.clear();
    hexahedra_.clear();
    boundary_quads_.clear();
    block_ids_.clear();
  }

private:
  std::vector<Point_3> points_;
  std::vector<Hexahedron> hexahedra_;
  std::vector<Boundary_quad> boundary_quads_;
  std::vector<std::size_t> block_ids_;
};

namespace internal {

// Before a mesh of `vertices` vertices is built: refuse it when its indices cannot number them.
template <class Hexahedral_mesh>
void check_number_of_vertices_fits(std::size_t vertices)
{
  if(vertices <= Hexahedral_mesh::max_number_of_vertices()) return;
  throw Sweep_error(Error_code::MESH_TOO_LARGE,
                    "the mesh would have " + std::to_string(vertices) + " vertices, more than the " +
                      std::to_string(Hexahedral_mesh::max_number_of_vertices()) +
                      " its " + std::to_string(8 * sizeof(typename Hexahedral_mesh::Index)) +
                      "-bit indices can number (use a larger element size, or define CGAL_SWEEP_MESHER_3_64_BIT_INDICES)");
}

} // namespace internal

} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_HEXAHEDRAL_MESH_3_H
