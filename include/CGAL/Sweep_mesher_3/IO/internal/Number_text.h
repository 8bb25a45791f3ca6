// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_INTERNAL_NUMBER_TEXT_H
#define CGAL_SWEEP_MESHER_3_IO_INTERNAL_NUMBER_TEXT_H

// Numbers as text for the writers' bulk loops: std::to_chars gives the shortest text that reads
// back as the same double (an exact round trip, as the streams' max_digits10 did) several times
// faster than the streams' formatting, which took 3 s of the 8.5 s of a million-hexahedron
// sweep_mesh run (measured with perf, VTU output).

#include <CGAL/number_utils.h>

#include <charconv>
#include <cstddef>
#include <ostream>

namespace CGAL {
namespace Sweep_3 {
namespace IO {
namespace internal {

inline void write_number(std::ostream& os, double x)
{
  char text[32];
  const std::to_chars_result end = std::to_chars(text, text + sizeof(text), x);
  os.write(text, end.ptr - text);
}

inline void write_number(std::ostream& os, std::size_t x)
{
  char text[24];
  const std::to_chars_result end = std::to_chars(text, text + sizeof(text), x);
  os.write(text, end.ptr - text);
}

// x, y and z separated by spaces.
template <class Point_3>
void write_point(std::ostream& os, const Point_3& p)
{
  write_number(os, double(CGAL::to_double(p.x())));
  os.put(' ');
  write_number(os, double(CGAL::to_double(p.y())));
  os.put(' ');
  write_number(os, double(CGAL::to_double(p.z())));
}

} // namespace internal
} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_INTERNAL_NUMBER_TEXT_H
