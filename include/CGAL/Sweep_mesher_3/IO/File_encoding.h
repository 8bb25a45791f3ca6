// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_FILE_ENCODING_H
#define CGAL_SWEEP_MESHER_3_IO_FILE_ENCODING_H

#include <CGAL/license/Sweep_mesher_3.h>

namespace CGAL {
namespace Sweep_3 {
namespace IO {

/// \ingroup PkgSweepMesher3IO
/// How the writers encode numbers. Binary files are about a third of the size of text ones and
/// are written without formatting a number; every reader we test (VTK, meshio, Gmsh) reads both.
enum class File_encoding
{
  BINARY, ///< VTU: raw appended data; MSH 4.1: binary sections
  ASCII   ///< text, every double in full precision (the shortest text that reads back exactly)
};

} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_FILE_ENCODING_H
