// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_OFF_H
#define CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_OFF_H

// The OFF reader: the ASCII subset a closed surface is written in.
//
//   [ST][C][N]OFF            the keyword, alone or followed by the counts on its line
//   V F [E]                  vertex, face and (ignored) edge counts
//   x y z [extras]           V lines: three finite coordinates; [ST][C][N]OFF add 2, 3 or 4, 3 numbers
//   k i_1 ... i_k [colour]   F lines: k >= 3 indices from 0 to V-1, then 0, 1, 3 or 4 colour numbers
//
// '#' starts a comment. Refused: binary and n-dimensional OFF, counts the file cannot hold (a
// vertex takes at least 6 bytes, a face 2), anything that is not a number where one is expected,
// indices out of range, a file that ends early, anything after the last face.

#include <CGAL/Sweep_mesher_3/IO/internal/Input_tokenizer.h>

#include <algorithm>
#include <string>

namespace CGAL {
namespace Sweep_3 {
namespace IO {
namespace internal {

inline void read_OFF(Input_file& file, Polygon_soup_data& soup)
{
  soup.format = "OFF";
  Line_tokenizer in(file, '#');
  if(!in.next_line()) file.fail(Error_code::UNREADABLE_FILE, "has no OFF header (only comments and blank lines)");

  // The keyword and its prefixes: ST (texture coordinates), C (colour), N (normal).
  const std::string_view keyword = in.expect_token("the keyword OFF");
  const std::string key(keyword);
  const bool off_suffix = key.size() >= 3 && key.compare(key.size() - 3, 3, "OFF") == 0;
  std::string prefix = off_suffix ? key.substr(0, key.size() - 3) : std::string();
  if(!off_suffix)
    in.fail("the file does not start with the keyword OFF (found " + quote_token(keyword) + ")");
  const bool texture = prefix.compare(0, 2, "ST") == 0;
  if(texture) prefix.erase(0, 2);
  const bool colour = !prefix.empty() && prefix[0] == 'C';
  if(colour) prefix.erase(0, 1);
  const bool normal = !prefix.empty() && prefix[0] == 'N';
  if(normal) prefix.erase(0, 1);
  if(!prefix.empty() && (prefix[0] == '4' || prefix[0] == 'n'))
    in.fail(quote_token(keyword) + ": only three-dimensional OFF is read");
  if(!prefix.empty())
    in.fail("the file does not start with the keyword OFF (found " + quote_token(keyword) + ")");

  std::string_view t;
  if(!in.next_token(t))
  {
    if(!in.next_line()) in.fail("the file ends after the keyword OFF, before the vertex and face counts");
    t = in.expect_token("the vertex count");
  }
  else if(lowercase(t) == "binary")
    in.fail("binary OFF is not read: write the file as ASCII OFF (or as binary STL or PLY)");
  const std::uint64_t nv = in.unsigned_integer(t, "a vertex count");
  const std::uint64_t nf = in.unsigned_integer(in.expect_token("the face count"), "a face count");
  if(in.next_token(t)) in.unsigned_integer(t, "an edge count");
  in.expect_end_of_line("the counts of vertices, faces and edges");

  // Checked before anything is allocated: "0 0 0\n" and "0\n" are the shortest lines (a face of
  // fewer than three vertices is refused below, with its own message).
  const std::uintmax_t room = file.remaining() + 1; // the last line needs no newline
  if(!fits(nv, 6, room))
    in.fail("the header declares " + counted(nv, "vertex", "vertices") + ", but the rest of the file (" +
            std::to_string(file.remaining()) + " bytes) has room for at most " + std::to_string(room / 6) +
            " (a vertex line takes at least 6 bytes)");
  if(!fits(nf, 2, room - 6 * nv))
    in.fail("the header declares " + counted(nf, "face", "faces") + ", but the file has room for at most " +
            std::to_string((room - 6 * nv) / 2) + " after its " + counted(nv, "vertex", "vertices") +
            " (a face line takes at least 2 bytes)");

  std::size_t extra_min = (texture ? 2 : 0) + (normal ? 3 : 0), extra_max = extra_min;
  if(colour) { extra_min += 3; extra_max += 4; }
  soup.points.reserve(std::size_t(nv));
  for(std::uint64_t v = 0; v < nv; ++v)
  {
    if(!in.next_line())
      in.fail("the file ends after " + std::to_string(v) + " of the " + counted(nv, "vertex", "vertices") +
              " the header declares");
    std::array<double, 3> p;
    for(int k = 0; k < 3; ++k)
      p[k] = in.coordinate(in.expect_token("coordinate " + std::string(1, char('x' + k)) + " of vertex " +
                                           std::to_string(v)));
    const std::size_t extras = in.remaining_tokens();
    if(extras < extra_min || extras > extra_max)
    {
      if(extra_max == 0) in.expect_end_of_line("the three coordinates of vertex " + std::to_string(v));
      in.fail("vertex " + std::to_string(v) + " has " + std::to_string(3 + extras) + " numbers; " + key +
              " gives each vertex " + std::to_string(3 + extra_min) +
              (extra_max > extra_min ? " or " + std::to_string(3 + extra_max) : std::string()));
    }
    while(in.next_token(t)) in.any_number(t);
    soup.points.push_back(p);
  }

  soup.polygons.reserve(std::size_t(std::min<std::uint64_t>(nf, room / 8))); // a triangle takes 8 bytes
  for(std::uint64_t f = 0; f < nf; ++f)
  {
    if(!in.next_line())
      in.fail("the file ends after " + std::to_string(f) + " of the " + counted(nf, "face", "faces") +
              " the header declares");
    const std::string face = "face " + std::to_string(f);
    const std::uint64_t k = in.unsigned_integer(in.expect_token("the vertex count of " + face),
                                                "the vertex count of " + face);
    if(k < 3)
      in.fail(face + " has " + counted(k, "vertex", "vertices") + ": fewer than three vertices, it has no area",
              Error_code::DEGENERATE_FACES);
    const std::size_t on_line = in.remaining_tokens();
    if(on_line < k)
      in.fail(face + " declares " + std::to_string(k) + " vertices, but the line has only " +
              std::to_string(on_line) + " more numbers");
    std::vector<std::size_t> polygon;
    polygon.reserve(std::size_t(k)); // no more than the tokens on the line
    for(std::uint64_t c = 0; c < k; ++c)
    {
      in.next_token(t);
      const std::uint64_t i = in.unsigned_integer(t, "a vertex index");
      if(i >= nv)
        in.fail(face + " refers to vertex " + std::to_string(i) + ", but the file has " +
                counted(nv, "vertex", "vertices") + " (indices start at 0)");
      polygon.push_back(std::size_t(i));
    }
    const std::size_t colours = on_line - std::size_t(k);
    if(colours == 2 || colours > 4)
      in.fail(face + " has " + std::to_string(colours) + " numbers after its " + std::to_string(k) +
              " vertex indices; a face colour has 1, 3 or 4 numbers");
    while(in.next_token(t)) in.any_number(t);
    soup.polygons.push_back(std::move(polygon));
  }
  if(in.next_line())
  {
    in.next_token(t);
    in.fail("unexpected " + quote_token(t) + " after the last of the " + counted(nf, "face", "faces") +
            " the header declares");
  }
}

} // namespace internal
} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_OFF_H
