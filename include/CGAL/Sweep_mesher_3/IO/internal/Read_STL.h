// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_STL_H
#define CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_STL_H

// The STL readers, ASCII and binary. A file is binary when its size is 84 + 50 n, n being the
// facet count at byte 80, or when it does not start with "solid" or "SOLID" (CGAL's rule, but
// for the upper case); otherwise it is ASCII.
//
// ASCII: one keyword line at a time, keywords in lower or upper case (some exporters write
// "SOLID", "FACET NORMAL"; a mixed-case "verteX" is refused as a typo):
//   solid [name] / facet normal nx ny nz / outer loop / vertex x y z (three times) / endloop /
//   endfacet / ... / endsolid [name], and nothing but blanks after it.
// Binary: an 80-byte header, a little-endian 32-bit facet count, and 50 bytes a facet (normal,
// three corners as 32-bit floats, a 16-bit attribute); the size must be exactly 84 + 50 n.
//
// Equal corners are merged while reading (an STL file repeats each point in every facet of it).
// Non-finite corners are refused here, before the merging, whose ordering NaN would break.

#include <CGAL/Sweep_mesher_3/IO/internal/Input_tokenizer.h>

#include <cstring>
#include <unordered_map>
#include <sstream>
#include <string>

namespace CGAL {
namespace Sweep_3 {
namespace IO {
namespace internal {

/// Whether an STL file of `size` bytes is read as binary.
inline bool is_binary_STL(const std::string& filename, std::uintmax_t size)
{
  char header[84] = {};
  std::ifstream in(filename, std::ios::binary);
  in.read(header, 84);
  const std::size_t got = std::size_t(in.gcount());
  if(got == 84)
  {
    std::uint32_t n = 0;
    std::memcpy(&n, header + 80, 4); // little endian, as on every platform we build on
    if(size == 84 + 50 * std::uintmax_t(n)) return true;
  }
  std::size_t i = 0;
  while(i < got && i < 80 && (is_blank(header[i]) || header[i] == '\n')) ++i;
  return !(i + 5 <= got && (std::strncmp(header + i, "solid", 5) == 0 || std::strncmp(header + i, "SOLID", 5) == 0));
}

/// Merges equal points as they come: the index of `p`, new or not. A hash table (a sorted map
/// was a tenth of reading 10^5 facets); -0 and +0 are the same point, as they compare equal.
class Point_merger
{
public:
  explicit Point_merger(Polygon_soup_data& soup) : soup_(soup) {}
  std::size_t operator()(const std::array<double, 3>& p)
  {
    std::array<double, 3> key = p;
    for(double& x : key)
      if(x == 0) x = 0.; // one bit pattern for +0 and -0
    const auto inserted = index_.emplace(key, soup_.points.size());
    if(inserted.second) soup_.points.push_back(p); // the first one met, as it was
    return inserted.first->second;
  }
  void reserve(std::size_t points) { index_.reserve(points); }

private:
  struct Bits_hash
  {
    std::size_t operator()(const std::array<double, 3>& p) const
    {
      std::uint64_t h = 0;
      for(double x : p)
      {
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        h = (h ^ bits) * 0x100000001b3ULL; // FNV-style mixing of the three bit patterns
        h ^= h >> 29;
      }
      return std::size_t(h);
    }
  };
  Polygon_soup_data& soup_;
  std::unordered_map<std::array<double, 3>, std::size_t, Bits_hash> index_; // finite points only
};

inline void read_binary_STL(Input_file& file, Polygon_soup_data& soup)
{
  soup.format = "STL (binary)";
  char header[84];
  if(file.size() < 84 || !file.read(header, 84))
    file.fail(Error_code::UNREADABLE_FILE,
              "the file has " + std::to_string(file.size()) + " bytes and does not start with 'solid': a binary STL "
              "file has at least 84 (an 80-byte header and the facet count), and an ASCII one starts with 'solid'");
  std::uint32_t n = 0;
  std::memcpy(&n, header + 80, 4);
  const std::uintmax_t expected = 84 + 50 * std::uintmax_t(n);
  if(file.size() != expected)
  {
    std::string why = file.size() < expected
      ? "it ends inside facet " + std::to_string((file.size() - 84) / 50)
      : std::to_string(file.size() - expected) + " bytes follow the last facet";
    file.fail_at_byte(80, "the header declares " + counted(n, "facet", "facets") + ", which take 84 + 50 x " +
                      std::to_string(n) + " = " + std::to_string(expected) + " bytes, but the file has " +
                      std::to_string(file.size()) + " (" + why + ")");
  }
  Point_merger merge(soup);
  soup.points_distinct = true;
  merge.reserve(std::size_t(n) / 2 + 16); // a closed triangulation has about half as many points as facets
  soup.polygons.reserve(n); // checked against the size above
  char record[50];
  for(std::uint32_t f = 0; f < n; ++f)
  {
    const std::uintmax_t at = file.offset();
    if(!file.read(record, 50)) file.fail_at_byte(at, "the file ends inside facet " + std::to_string(f));
    std::vector<std::size_t> polygon(3);
    for(int c = 0; c < 3; ++c)
    {
      float xyz[3];
      std::memcpy(xyz, record + 12 + 12 * c, 12);
      if(!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
      {
        std::ostringstream where;
        where << "(" << xyz[0] << ", " << xyz[1] << ", " << xyz[2] << ")";
        file.fail_at_byte(at + 12 + 12 * std::uintmax_t(c),
                          "facet " + std::to_string(f) + ", corner " + std::to_string(c) +
                          ", has the non-finite coordinate " + where.str() +
                          " (facets and corners counted from 0). Fix or remove that facet",
                          Error_code::NON_FINITE_COORDINATE);
      }
      polygon[std::size_t(c)] = merge({double(xyz[0]), double(xyz[1]), double(xyz[2])});
    }
    soup.polygons.push_back(std::move(polygon));
  }
}

/// Whether `t` is `keyword` (lower case) in lower or in upper case.
inline bool is_STL_keyword(std::string_view t, const char* keyword)
{
  if(t == keyword) return true;
  std::string upper(keyword);
  for(char& c : upper) c = char(c - 'a' + 'A');
  return t == upper;
}

inline void read_ASCII_STL(Input_file& file, Polygon_soup_data& soup)
{
  soup.format = "STL (ASCII)";
  Line_tokenizer in(file, '\0');
  std::string_view t;
  // The next line, which must start with `keyword` (any letter case).
  auto expect_line = [&](const char* keyword, const std::string& where) {
    if(!in.next_line())
      in.fail("the file ends " + where + ", where '" + keyword + "' should be (no 'endsolid')");
    in.next_token(t);
    if(!is_STL_keyword(t, keyword))
      in.fail("expected '" + std::string(keyword) + "' " + where + ", found " + quote_token(t));
  };
  expect_line("solid", "at the start");
  Point_merger merge(soup);
  soup.points_distinct = true;
  for(;;)
  {
    const std::string after = "after " + counted(soup.polygons.size(), "facet", "facets");
    if(!in.next_line())
      in.fail("the file ends " + after + " without 'endsolid'");
    in.next_token(t);
    if(is_STL_keyword(t, "endsolid")) break;
    if(!is_STL_keyword(t, "facet")) in.fail("expected 'facet' or 'endsolid' " + after + ", found " + quote_token(t));
    const std::string facet = "facet " + std::to_string(soup.polygons.size());
    t = in.expect_token("'normal'");
    if(!is_STL_keyword(t, "normal")) in.fail("expected 'normal' after 'facet', found " + quote_token(t));
    for(int k = 0; k < 3; ++k) in.any_number(in.expect_token("the normal of " + facet));
    in.expect_end_of_line("the normal of " + facet);
    expect_line("outer", "in " + facet);
    t = in.expect_token("'loop'");
    if(!is_STL_keyword(t, "loop")) in.fail("expected 'loop' after 'outer', found " + quote_token(t));
    in.expect_end_of_line("'outer loop'");
    std::vector<std::size_t> polygon(3);
    for(int c = 0; c < 3; ++c)
    {
      expect_line("vertex", "as corner " + std::to_string(c) + " of " + facet);
      std::array<double, 3> p;
      for(int k = 0; k < 3; ++k) p[k] = in.coordinate(in.expect_token("a coordinate of the vertex"));
      in.expect_end_of_line("the three coordinates of the vertex");
      polygon[std::size_t(c)] = merge(p);
    }
    expect_line("endloop", "after the three vertices of " + facet + " (a facet is a triangle)");
    in.expect_end_of_line("'endloop'");
    expect_line("endfacet", "in " + facet);
    in.expect_end_of_line("'endfacet'");
    soup.polygons.push_back(std::move(polygon));
  }
  if(in.next_line())
  {
    in.next_token(t);
    in.fail("unexpected " + quote_token(t) + " after 'endsolid' (one solid per file)");
  }
}

} // namespace internal
} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_STL_H
