// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_QUAD_TEMPLATES_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_QUAD_TEMPLATES_H

// The cap mesher's templates: how a coarse triangle or quad, its sides divided into fine
// segments, is split into quadrilaterals.

#include <CGAL/Sweep_mesher_3/internal/Cap_meshing/Uv_loop_coarsening.h>

#include <CGAL/number_utils.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace internal {
namespace uv_quad {

// Node positions and quads under construction; a side of a coarse triangle is its list of
// node ids from one corner to the next (corners included).
struct Quad_builder
{
  std::vector<Uv> nodes;
  std::vector<std::array<std::size_t, 4>> quads;
  double quality_min = -1, quality_sum = 0;
  std::size_t narrow_gap_quads = 0; // coarse quads split across a narrow gap (split_2121())
  std::size_t add(const Uv& p)
  {
    nodes.push_back(p);
    return nodes.size() - 1;
  }
  void quad(std::size_t a, std::size_t b, std::size_t c, std::size_t d) { quads.push_back({a, b, c, d}); }
  void quad_reversed(std::size_t a, std::size_t b, std::size_t c, std::size_t d) { quads.push_back({d, c, b, a}); }
  Uv at(std::size_t i) const { return nodes[i]; }

  // Sides with 2, 2, 2 segments: centroid and three midpoints (three quads).
  void split_222(const std::array<std::vector<std::size_t>, 3>& s)
  {
    const std::size_t A = s[0][0], mAB = s[0][1], B = s[1][0], mBC = s[1][1], C = s[2][0], mCA = s[2][1];
    const Uv corners = (1. / 3.) * (at(A) + at(B) + at(C));
    const Uv middles = (1. / 3.) * (at(mAB) + at(mBC) + at(mCA));
    const std::size_t G = add(0.5 * (corners + middles));
    quad(A, mAB, G, mCA);
    quad(B, mBC, G, mAB);
    quad(C, mCA, G, mBC);
  }
  // A coarse quad with 2 segments per side: centre and four midpoints (four quads).
  void split_2222(const std::vector<std::size_t>& ab, const std::vector<std::size_t>& bc,
                  const std::vector<std::size_t>& cd, const std::vector<std::size_t>& da)
  {
    const std::size_t A = ab[0], mAB = ab[1], B = bc[0], mBC = bc[1], C = cd[0], mCD = cd[1], D = da[0], mDA = da[1];
    const Uv corners = 0.25 * (at(A) + at(B) + at(C) + at(D));
    const Uv middles = 0.25 * (at(mAB) + at(mBC) + at(mCD) + at(mDA));
    const std::size_t G = add(0.5 * (corners + middles));
    quad(A, mAB, G, mDA);
    quad(B, mBC, G, mAB);
    quad(C, mCD, G, mBC);
    quad(D, mDA, G, mCD);
  }
  // A coarse quad across a narrow gap (Narrow_gaps.h): sides AB and CD with 2 segments on the
  // boundary, BC and DA with 1 across the gap; two quads side by side, one row across.
  void split_2121(const std::vector<std::size_t>& ab, const std::vector<std::size_t>& bc,
                  const std::vector<std::size_t>& cd, const std::vector<std::size_t>& da)
  {
    const std::size_t A = ab[0], mAB = ab[1], B = bc[0], C = cd[0], mCD = cd[1], D = da[0];
    quad(A, mAB, mCD, D);
    quad(mAB, B, C, mCD);
  }
  // Sides with 3, 3, 2 segments (AB, BC, CA): three structured blocks meeting at G, near B.
  void split_332(const std::array<std::vector<std::size_t>, 3>& s)
  {
    const std::size_t A = s[0][0], a1 = s[0][1], a2 = s[0][2], B = s[1][0], b1 = s[1][1], b2 = s[1][2];
    const std::size_t C = s[2][0], c1 = s[2][1];
    const Uv centroid = (1. / 3.) * (at(A) + at(B) + at(C));
    const std::size_t G = add(0.5 * (at(a2) + at(b1) - at(B)) + 0.5 * centroid);
    const std::size_t R = add(0.5 * (at(G) + at(c1)));
    quad(A, a1, R, c1);
    quad(a1, a2, G, R);
    quad(a2, B, b1, G);
    quad(b1, b2, R, G);
    quad(b2, C, c1, R);
  }
  // Sides with 1, 3, 2 segments (AB, BC, CA): four quads. With mirror, the triangle is given
  // clockwise as (C, B, A) of the counterclockwise one, and quads are reversed.
  void split_132(std::size_t A, std::size_t B, std::size_t b1, std::size_t b2, std::size_t C, std::size_t c1,
                 bool mirror)
  {
    const std::size_t P = add((1. / 3.) * (at(A) + at(B) + at(C)));
    const std::size_t Q = add((1. / 3.) * (at(P) + at(b2) + at(c1)));
    const std::array<std::array<std::size_t, 4>, 4> q = {{{A, B, b1, P}, {P, b1, b2, Q}, {Q, b2, C, c1}, {A, P, Q, c1}}};
    for(const auto& f : q)
      if(mirror) quad_reversed(f[0], f[1], f[2], f[3]);
      else quad(f[0], f[1], f[2], f[3]);
  }
};

template <class Point_2>
Uv to_uv(const Point_2& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

} // namespace uv_quad
} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_CAP_MESHING_QUAD_TEMPLATES_H
