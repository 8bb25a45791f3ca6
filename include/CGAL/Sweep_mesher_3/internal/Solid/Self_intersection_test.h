// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SELF_INTERSECTION_TEST_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SELF_INTERSECTION_TEST_H

// Whether a triangle mesh intersects itself, with the answer of
// PMP::does_self_intersect() (CGAL 5.5): two triangles that share an edge intersect when they
// are coplanar and folded onto each other; two that share a vertex only, when the edge opposite
// that vertex in one meets the other triangle; two others, when they meet at all; a degenerate
// triangle counts as an intersection. Several times faster on large meshes (at 10^6 triangles, one
// thread: 1.3-1.5 s against PMP's 6-7 s, measured on the inputs of scaling_input.py): PMP's
// box intersection runs on one box per triangle, which on a fine surface overlaps a dozen
// neighbours' boxes each; here the boxes are those of clusters of triangles consecutive along a
// Morton curve, and the triangles of two overlapping clusters are paired by their own boxes. The
// exact tests are filtered by the planes: a segment strictly on one side of a triangle's plane
// cannot meet it. Every test is an exact predicate of the kernel, so the answer is exact.

#include <CGAL/Sweep_mesher_3/internal/Parallel_for.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {

template <class Point_3>
class Self_intersection_test
{
  typedef typename Kernel_traits<Point_3>::Kernel Kernel;
  typedef typename Kernel::Triangle_3 Triangle_3;
  typedef typename Kernel::Segment_3 Segment_3;
  typedef std::array<std::size_t, 3> Corners;
  typedef CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t, CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS> Cluster_box;

public:
  // Triangles of a cluster: small enough that pairing two clusters' triangles by their boxes
  // costs little, large enough to divide the boxes the box intersection sorts (8 and 16 measured
  // alike, 32 a tenth slower, on 10^6-triangle STL exports of a cylinder and a filleted slab).
  static constexpr std::size_t cluster_size = 16;

  explicit Self_intersection_test(const Surface_mesh<Point_3>& mesh)
  {
    points_.reserve(mesh.number_of_vertices());
    std::vector<std::size_t> index(mesh.num_vertices(), 0);
    for(auto v : vertices(mesh))
    {
      index[std::size_t(v)] = points_.size();
      points_.push_back(mesh.point(v));
    }
    corners_.reserve(mesh.number_of_faces());
    for(auto f : faces(mesh))
    {
      Corners c;
      std::size_t i = 0;
      for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
        if(i < 3) c[i++] = index[std::size_t(v)];
      corners_.push_back(c);
    }
  }

  // Whether two triangles intersect other than along what they share (or one is degenerate).
  bool any() const
  {
    const std::size_t n = corners_.size();
    std::vector<Bbox_3> boxes(n);
    std::atomic<bool> found(false);
    parallel_for_blocks(n, 4096, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        const Corners& c = corners_[f];
        boxes[f] = points_[c[0]].bbox() + points_[c[1]].bbox() + points_[c[2]].bbox();
        if(Kernel().collinear_3_object()(points_[c[0]], points_[c[1]], points_[c[2]])) found = true;
      }
    });
    if(found) return true;

    const std::vector<std::size_t> order = faces_along_morton_curve(boxes);
    const std::size_t clusters = (n + cluster_size - 1) / cluster_size;
    std::vector<Cluster_box> cluster_boxes(clusters);
    parallel_for_blocks(clusters, 256, [&](std::size_t begin, std::size_t end) {
      for(std::size_t k = begin; k < end; ++k)
      {
        Bbox_3 box;
        for(std::size_t i = k * cluster_size; i < std::min(n, (k + 1) * cluster_size); ++i) box += boxes[order[i]];
        cluster_boxes[k] = Cluster_box(box, k);
        if(!found && pairs_intersect(k, k, box, order, boxes)) found = true;
      }
    });
    if(found) return true;

    // By pointer, as PMP does: box_self_intersection_d() works on copies, and the boxes' ids are
    // their addresses (copied boxes by value lose pairs: seen on the test's damaged cylinders).
    std::vector<const Cluster_box*> pointers(clusters);
    for(std::size_t k = 0; k < clusters; ++k) pointers[k] = &cluster_boxes[k];
    const auto overlapping = [&](const Cluster_box* a, const Cluster_box* b) {
      if(!found && pairs_intersect(a->info(), b->info(), b->bbox(), order, boxes)) found = true;
    };
    CGAL::box_self_intersection_d<CGAL::Parallel_if_available_tag>(pointers.begin(), pointers.end(), overlapping,
                                                                   std::ptrdiff_t(2000));
    return found;
  }

private:
  static std::uint64_t spread_bits(std::uint64_t x) // 21 bits to every third of 63
  {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
  }

  // The faces sorted by the Morton code of their boxes' centres: consecutive faces lie close.
  // Only the grouping depends on the order, never the answer: coordinates near the double range
  // (whose extent or centre overflows) get a clamped key instead of an undefined conversion
  // (found by the reader's fuzzer).
  static std::vector<std::size_t> faces_along_morton_curve(const std::vector<Bbox_3>& boxes)
  {
    Bbox_3 all;
    for(const Bbox_3& b : boxes) all += b;
    const auto cell = [&all](const Bbox_3& b, int d) -> std::uint64_t {
      const double centre = 0.5 * b.min(d) + 0.5 * b.max(d);
      double t = (centre - all.min(d)) / (all.max(d) - all.min(d));
      if(!(t >= 0)) t = 0; // NaN (a zero or infinite extent) too
      if(t > 1) t = 1;
      return std::uint64_t(t * double((1 << 21) - 1));
    };
    std::vector<std::pair<std::uint64_t, std::size_t>> keyed(boxes.size());
    parallel_for_blocks(boxes.size(), 4096, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        std::uint64_t code = 0;
        for(int d = 0; d < 3; ++d) code |= spread_bits(cell(boxes[f], d)) << d;
        keyed[f] = std::make_pair(code, f);
      }
    });
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::size_t> order(boxes.size());
    for(std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
    return order;
  }

  // Whether a triangle of cluster a meets one of cluster b, whose box is b_box (each pair of a
  // cluster once).
  bool pairs_intersect(std::size_t a, std::size_t b, const Bbox_3& b_box, const std::vector<std::size_t>& order,
                       const std::vector<Bbox_3>& boxes) const
  {
    const std::size_t n = order.size();
    const std::size_t a_end = std::min(n, (a + 1) * cluster_size), b_end = std::min(n, (b + 1) * cluster_size);
    for(std::size_t i = a * cluster_size; i < a_end; ++i)
    {
      if(!CGAL::do_overlap(boxes[order[i]], b_box)) continue;
      for(std::size_t j = (a == b ? i + 1 : b * cluster_size); j < b_end; ++j)
        if(CGAL::do_overlap(boxes[order[i]], boxes[order[j]]) && faces_intersect(order[i], order[j])) return true;
    }
    return false;
  }

  // The sign of the point p against the plane of the face f.
  CGAL::Orientation side(const Corners& f, const Point_3& p) const
  {
    return CGAL::orientation(points_[f[0]], points_[f[1]], points_[f[2]], p);
  }

  // Whether the segment pq can be shown not to meet the triangle f by f's plane.
  bool strictly_on_one_side(const Corners& f, const Point_3& p, const Point_3& q) const
  {
    const CGAL::Orientation sp = side(f, p);
    return sp != CGAL::COPLANAR && sp == side(f, q);
  }

  Triangle_3 triangle(const Corners& f) const { return Triangle_3(points_[f[0]], points_[f[1]], points_[f[2]]); }

  bool faces_intersect(std::size_t fi, std::size_t gi) const
  {
    const Corners& f = corners_[fi];
    const Corners& g = corners_[gi];
    int shared = 0, fs = -1, gs = -1; // fs, gs: the corners of a shared vertex
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        if(f[i] == g[j])
        {
          ++shared;
          fs = i;
          gs = j;
        }
    if(shared == 3) return true; // the same triangle twice, folded onto itself
    if(shared == 2)
    {
      // A shared edge: folded when the opposite corners are coplanar and on the same side of it.
      int f_apex = 0, g_apex = 0;
      for(int i = 0; i < 3; ++i)
      {
        if(f[i] != g[0] && f[i] != g[1] && f[i] != g[2]) f_apex = i;
        if(g[i] != f[0] && g[i] != f[1] && g[i] != f[2]) g_apex = i;
      }
      const Point_3& p = points_[f[(f_apex + 1) % 3]];
      const Point_3& q = points_[f[(f_apex + 2) % 3]];
      const Point_3& r = points_[f[f_apex]];
      const Point_3& s = points_[g[g_apex]];
      return CGAL::coplanar(p, q, r, s) && CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE;
    }
    if(shared == 1)
    {
      // A shared vertex: the opposite edge of one meets the other triangle.
      const Point_3& f1 = points_[f[(fs + 1) % 3]];
      const Point_3& f2 = points_[f[(fs + 2) % 3]];
      const Point_3& g1 = points_[g[(gs + 1) % 3]];
      const Point_3& g2 = points_[g[(gs + 2) % 3]];
      if(!strictly_on_one_side(f, g1, g2) && CGAL::do_intersect(triangle(f), Segment_3(g1, g2))) return true;
      return !strictly_on_one_side(g, f1, f2) && CGAL::do_intersect(triangle(g), Segment_3(f1, f2));
    }
    const CGAL::Orientation s0 = side(f, points_[g[0]]);
    if(s0 != CGAL::COPLANAR && s0 == side(f, points_[g[1]]) && s0 == side(f, points_[g[2]])) return false;
    return CGAL::do_intersect(triangle(f), triangle(g));
  }

  std::vector<Point_3> points_;
  std::vector<Corners> corners_;
};

// Whether the triangle mesh intersects itself, as PMP::does_self_intersect() answers.
template <class Point_3>
bool surface_self_intersects(const Surface_mesh<Point_3>& mesh)
{
  return Self_intersection_test<Point_3>(mesh).any();
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_SOLID_SELF_INTERSECTION_TEST_H
