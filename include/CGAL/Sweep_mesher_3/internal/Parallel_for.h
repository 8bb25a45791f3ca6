// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_INTERNAL_PARALLEL_FOR_H
#define CGAL_SWEEP_MESHER_3_INTERNAL_PARALLEL_FOR_H

#include <CGAL/license/Sweep_mesher_3.h>

#include <cstddef>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

namespace CGAL {
namespace Sweep_3 {
namespace internal {

// Calls body(begin, end) on consecutive blocks of [0, n), in parallel when the program links TBB
// (CGAL::TBB_support defines CGAL_LINKED_WITH_TBB), in order otherwise. Each index is handled by
// exactly one call and the body writes only its own indices, so that the result does not depend
// on the number of threads; reductions are done afterwards, in index order, by the caller.
template <class Body>
void parallel_for_blocks(std::size_t n, std::size_t grain, const Body& body)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(n > grain)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&body](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
    return;
  }
#else
  (void)grain;
#endif
  if(n > 0) body(std::size_t(0), n);
}

// The threads that parallel_for_blocks() may use: 1 without TBB.
inline std::size_t parallel_threads()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::size_t(tbb::this_task_arena::max_concurrency());
#else
  return 1;
#endif
}

} // namespace internal
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_INTERNAL_PARALLEL_FOR_H
