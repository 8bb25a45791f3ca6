// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_OBJ_H
#define CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_OBJ_H

// The OBJ reader: the polygonal subset of Wavefront OBJ a closed surface is written in.
//
//   v x y z [w | r g b [a]]     a vertex: three finite coordinates, then a weight or a colour
//   f v[/vt[/vn]] ...           a face of at least three vertices, indices from 1 (or negative,
//                               counted back from the last vertex read)
//   vt, vn, vp                  texture coordinates, normals, parameters: 1 to 4 numbers, ignored
//   g, o, s, usemtl, mtllib     groups, objects, smoothing, materials: ignored
//
// '#' starts a comment. Refused: any other keyword (l and p elements included: a surface has
// only faces), anything that is not a number or an index where one is expected, an index of a
// vertex the file does not have.

#include <CGAL/Sweep_mesher_3/IO/internal/Input_tokenizer.h>

#include <string>

namespace CGAL {
namespace Sweep_3 {
namespace IO {
namespace internal {

inline void read_OBJ(Input_file& file, Polygon_soup_data& soup)
{
  soup.format = "OBJ";
  Line_tokenizer in(file, '#');
  // Faces may use vertices given after them: the largest index is checked at the end.
  std::uint64_t largest = 0, largest_face = 0;
  std::size_t largest_line = 0;
  std::string_view t;
  while(in.next_line())
  {
    const std::string_view keyword = in.expect_token("a keyword");
    if(keyword == "v")
    {
      std::array<double, 3> p;
      for(int k = 0; k < 3; ++k)
        p[k] = in.coordinate(in.expect_token("coordinate " + std::string(1, char('x' + k)) + " of vertex " +
                                             std::to_string(soup.points.size() + 1)));
      const std::size_t extras = in.remaining_tokens();
      if(extras == 2 || extras > 4)
        in.fail("vertex " + std::to_string(soup.points.size() + 1) + " has " + std::to_string(3 + extras) +
                " numbers; a vertex has 3, 4 (with a weight), 6 or 7 (with a colour)");
      while(in.next_token(t)) in.any_number(t);
      soup.points.push_back(p);
    }
    else if(keyword == "vt" || keyword == "vn" || keyword == "vp")
    {
      const std::size_t n = in.remaining_tokens();
      if(n == 0 || n > 4) in.fail(quote_token(keyword) + " has " + std::to_string(n) + " numbers, expected 1 to 4");
      while(in.next_token(t)) in.any_number(t);
    }
    else if(keyword == "f")
    {
      const std::string face = "face " + std::to_string(soup.polygons.size() + 1);
      const std::size_t n = in.remaining_tokens();
      if(n < 3)
        in.fail(face + " has " + counted(n, "vertex", "vertices") + ": fewer than three vertices, it has no area",
                Error_code::DEGENERATE_FACES);
      std::vector<std::size_t> polygon;
      polygon.reserve(n);
      while(in.next_token(t))
      {
        // v, v/vt, v//vn or v/vt/vn
        const std::size_t slash = t.find('/');
        const std::string_view vertex = t.substr(0, slash);
        if(slash != std::string_view::npos)
        {
          const std::string_view rest = t.substr(slash + 1);
          const std::size_t second = rest.find('/');
          const std::string_view vt = rest.substr(0, second);
          const std::string_view vn = second == std::string_view::npos ? std::string_view() : rest.substr(second + 1);
          if((vt.empty() && second == std::string_view::npos) || (second != std::string_view::npos && vn.empty()) ||
             vn.find('/') != std::string_view::npos)
            in.fail(quote_token(t) + " is not a face corner (v, v/vt, v//vn or v/vt/vn)");
          if(!vt.empty() && in.signed_integer(vt, "a texture coordinate index") == 0)
            in.fail("texture coordinate index 0 in " + quote_token(t) + ": OBJ indices start at 1");
          if(!vn.empty() && in.signed_integer(vn, "a normal index") == 0)
            in.fail("normal index 0 in " + quote_token(t) + ": OBJ indices start at 1");
        }
        const std::int64_t i = in.signed_integer(vertex, "a vertex index");
        if(i == 0) in.fail(face + " refers to vertex 0: OBJ indices start at 1");
        std::uint64_t index;
        if(i < 0)
        {
          const std::uint64_t back = std::uint64_t(0) - std::uint64_t(i);
          if(back > soup.points.size())
            in.fail(face + " refers to vertex " + std::string(vertex) + ", " + std::to_string(back) +
                    " back, but only " + counted(soup.points.size(), "vertex comes", "vertices come") +
                    " before it");
          index = soup.points.size() - back;
        }
        else index = std::uint64_t(i) - 1;
        if(index >= largest)
        {
          largest = index;
          largest_face = soup.polygons.size() + 1;
          largest_line = in.line_number();
        }
        polygon.push_back(std::size_t(index));
      }
      soup.polygons.push_back(std::move(polygon));
    }
    else if(keyword == "g" || keyword == "o" || keyword == "s" || keyword == "usemtl" || keyword == "mtllib")
      continue; // names, ignored
    else if(keyword == "l" || keyword == "p")
      in.fail("a " + std::string(keyword == "l" ? "line" : "point") + " element (" + quote_token(keyword) +
              ") is not part of a closed surface: remove it");
    else
      in.fail("unknown keyword " + quote_token(keyword) +
              " (a surface has v and f lines, and may have vt, vn, vp, g, o, s, usemtl and mtllib lines)");
  }
  if(!soup.polygons.empty() && largest >= soup.points.size())
    file.fail(Error_code::UNREADABLE_FILE,
              "line " + std::to_string(largest_line) + ": face " + std::to_string(largest_face) + " refers to vertex " +
              std::to_string(largest + 1) + ", but the file has " + counted(soup.points.size(), "vertex", "vertices") +
              " (indices start at 1)");
}

} // namespace internal
} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_OBJ_H
