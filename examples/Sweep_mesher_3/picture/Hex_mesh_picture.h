// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef SWEEP_MESHER_3_HEX_MESH_PICTURE_H
#define SWEEP_MESHER_3_HEX_MESH_PICTURE_H

// Offscreen pictures of a hexahedral mesh with VTK. The interface is plain standard C++ so
// that neither CGAL nor VTK leaks from one side to the other: the renderer is a small static
// library of its own, built only with -DSWEEP_MESHER_3_WITH_VTK=ON.

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace Sweep_mesher_3_picture {

struct Hex_mesh_picture_options
{
  int width = 1200;
  int height = 900;
  bool cut = false;  // add a view of the middle layer of cells colored by scaled Jacobian
  std::string title; // one line of text at the top, e.g. "spring: 22740 hexahedra, min SJ 0.53"
  // an assembly's block (1, 2, ...) of each hexahedron: the boundary is colored by block; empty: grey
  std::vector<std::size_t> cell_blocks;
};

/// Thrown when no picture can be made (no X display, VTK error, PNG not written). Nothing is
/// left at the output path then.
struct Picture_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Checks that the renderer can open an X display. Debian's VTK renders through X11 only and
/// aborts the whole process when it cannot, so this is done first, where failing is still clean.
/// \throws Picture_error when `DISPLAY` is unset or empty, or names a display that does not open
void check_picture_display();

/// Renders the boundary surface of the mesh with its element edges, and with `options.cut` the
/// hexahedra of layer `max(cell_layers) / 2` colored by `scaled_jacobians` on a fixed [0,1] map,
/// then writes a PNG atomically (temporary file in the same directory, then rename).
///
/// `hexahedra` use the VTK_HEXAHEDRON node order; `scaled_jacobians` and `cell_layers` have one
/// entry per hexahedron (both may be empty when `options.cut` is false).
/// Needs an X display (Debian's VTK is built for X11): run under `xvfb-run -a` on a server.
/// \throws Picture_error
void write_hex_mesh_picture(const std::string& png_filename,
                            const std::vector<std::array<double, 3>>& points,
                            const std::vector<std::array<std::size_t, 8>>& hexahedra,
                            const std::vector<double>& scaled_jacobians,
                            const std::vector<std::size_t>& cell_layers,
                            const Hex_mesh_picture_options& options);

/// The layer of each cell of a swept mesh whose node `i` of layer `k` is `k * nodes_per_layer + i`:
/// a cell between layers k and k+1 has its smallest node in layer k, whatever the cell order.
inline std::vector<std::size_t> layers_of_swept_cells(const std::vector<std::array<std::size_t, 8>>& hexahedra,
                                                      std::size_t nodes_per_layer)
{
  std::vector<std::size_t> layers;
  layers.reserve(hexahedra.size());
  for(const auto& h : hexahedra)
    layers.push_back(nodes_per_layer ? *std::min_element(h.begin(), h.end()) / nodes_per_layer : 0);
  return layers;
}

} // namespace Sweep_mesher_3_picture

#endif // SWEEP_MESHER_3_HEX_MESH_PICTURE_H
