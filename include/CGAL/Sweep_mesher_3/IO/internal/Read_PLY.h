// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_PLY_H
#define CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_PLY_H

// The PLY reader, ASCII and binary (either byte order).
//
// Header: "ply", "format ascii|binary_little_endian|binary_big_endian 1.0", then "element NAME
// COUNT" lines each followed by its "property TYPE NAME" and "property list COUNT_TYPE TYPE NAME"
// lines, "comment" and "obj_info" lines anywhere, and "end_header". Types: char uchar short ushort
// int uint float double and their int8 ... float64 names.
// Data: the elements in header order; in ASCII one line an element, with exactly its properties.
// The element "vertex" needs scalar properties x, y, z; the element "face" a list of integers
// "vertex_indices" (or "vertex_index") of at least three indices from 0 to the vertex count - 1.
// Other elements and properties are read (so they must be well formed) and ignored.
//
// Refused: any other header line (a property before any element among them: CGAL 5.5 crashes
// there), an element without properties, counts the file cannot hold (checked before anything is
// allocated: each property takes at least its size in binary, two bytes in ASCII), values out of
// their type's range, a file that ends early, and any byte after the last element.

#include <CGAL/Sweep_mesher_3/IO/internal/Input_tokenizer.h>

#include <algorithm>
#include <string>

namespace CGAL {
namespace Sweep_3 {
namespace IO {
namespace internal {

enum class Ply_type { INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64 };

inline bool ply_type(std::string_view word, Ply_type& type)
{
  static const std::pair<const char*, Ply_type> names[] = {
    {"char", Ply_type::INT8},    {"int8", Ply_type::INT8},     {"uchar", Ply_type::UINT8},
    {"uint8", Ply_type::UINT8},  {"short", Ply_type::INT16},   {"int16", Ply_type::INT16},
    {"ushort", Ply_type::UINT16}, {"uint16", Ply_type::UINT16}, {"int", Ply_type::INT32},
    {"int32", Ply_type::INT32},  {"uint", Ply_type::UINT32},   {"uint32", Ply_type::UINT32},
    {"float", Ply_type::FLOAT32}, {"float32", Ply_type::FLOAT32}, {"double", Ply_type::FLOAT64},
    {"float64", Ply_type::FLOAT64}};
  for(const auto& n : names)
    if(word == n.first) { type = n.second; return true; }
  return false;
}

inline std::size_t ply_size(Ply_type t)
{
  switch(t)
  {
    case Ply_type::INT8: case Ply_type::UINT8: return 1;
    case Ply_type::INT16: case Ply_type::UINT16: return 2;
    case Ply_type::INT32: case Ply_type::UINT32: case Ply_type::FLOAT32: return 4;
    default: return 8;
  }
}

inline bool ply_is_integer(Ply_type t) { return t != Ply_type::FLOAT32 && t != Ply_type::FLOAT64; }

inline void ply_range(Ply_type t, std::int64_t& low, std::int64_t& high)
{
  switch(t)
  {
    case Ply_type::INT8: low = -128; high = 127; break;
    case Ply_type::UINT8: low = 0; high = 255; break;
    case Ply_type::INT16: low = -32768; high = 32767; break;
    case Ply_type::UINT16: low = 0; high = 65535; break;
    case Ply_type::INT32: low = -2147483648LL; high = 2147483647LL; break;
    default: low = 0; high = 4294967295LL; break;
  }
}

struct Ply_property
{
  std::string name;
  bool list = false;
  Ply_type count_type = Ply_type::UINT8; // lists only
  Ply_type type = Ply_type::FLOAT32;
};

struct Ply_element
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<Ply_property> properties;
  std::size_t line = 0; // of its header line, for messages
};

/// One value of the data, as a double and, for the integer types, as an integer.
struct Ply_value
{
  double real = 0;
  std::int64_t integer = 0;
};

// Reads one binary value; false if the file ends first.
inline bool read_ply_binary(Input_file& file, Ply_type t, bool big_endian, Ply_value& value)
{
  unsigned char b[8];
  const std::size_t n = ply_size(t);
  if(!file.read(reinterpret_cast<char*>(b), n)) return false;
  const std::uint16_t probe = 1;
  const bool host_little = *reinterpret_cast<const unsigned char*>(&probe) == 1;
  if(big_endian == host_little) std::reverse(b, b + n);
  switch(t)
  {
    case Ply_type::INT8: { std::int8_t v; std::memcpy(&v, b, 1); value.integer = v; break; }
    case Ply_type::UINT8: value.integer = b[0]; break;
    case Ply_type::INT16: { std::int16_t v; std::memcpy(&v, b, 2); value.integer = v; break; }
    case Ply_type::UINT16: { std::uint16_t v; std::memcpy(&v, b, 2); value.integer = v; break; }
    case Ply_type::INT32: { std::int32_t v; std::memcpy(&v, b, 4); value.integer = v; break; }
    case Ply_type::UINT32: { std::uint32_t v; std::memcpy(&v, b, 4); value.integer = v; break; }
    case Ply_type::FLOAT32: { float v; std::memcpy(&v, b, 4); value.real = v; return true; }
    case Ply_type::FLOAT64: { double v; std::memcpy(&v, b, 8); value.real = v; return true; }
  }
  value.real = double(value.integer);
  return true;
}

// The header of a PLY file: its format and its elements.
struct Ply_header
{
  bool ascii = false, big_endian = false;
  std::vector<Ply_element> elements;
};

inline Ply_header read_ply_header(Input_file& file, Line_tokenizer& in)
{
  std::string_view t;
  if(!in.next_line() || in.line_number() != 1 || !in.next_token(t) || t != "ply" || !in.at_end_of_line())
    file.fail(Error_code::UNREADABLE_FILE, "line 1: a PLY file starts with a line 'ply'");
  auto next_header_line = [&]() -> std::string_view {
    for(;;)
    {
      if(!in.next_line()) in.fail("the file ends in the header, before 'end_header'");
      in.next_token(t);
      if(t != "comment" && t != "obj_info") return t;
    }
  };
  t = next_header_line();
  if(t != "format") in.fail("expected 'format' after 'ply', found " + quote_token(t));
  t = in.expect_token("the format");
  Ply_header h;
  h.ascii = t == "ascii";
  h.big_endian = t == "binary_big_endian";
  if(!h.ascii && !h.big_endian && t != "binary_little_endian")
    in.fail(quote_token(t) + " is not a PLY format (ascii, binary_little_endian or binary_big_endian)");
  t = in.expect_token("the format version");
  if(t != "1.0") in.fail("PLY version " + quote_token(t) + " is not read (only 1.0)");
  in.expect_end_of_line("the format");

  std::vector<Ply_element>& elements = h.elements;
  for(;;)
  {
    t = next_header_line();
    if(t == "end_header") { in.expect_end_of_line("'end_header'"); break; }
    if(t == "element")
    {
      Ply_element e;
      e.name = std::string(in.expect_token("the element name"));
      e.count = in.unsigned_integer(in.expect_token("the element count"), "an element count");
      e.line = in.line_number();
      in.expect_end_of_line("the element count");
      for(const Ply_element& other : elements)
        if(other.name == e.name) in.fail("a second element " + quote_token(e.name));
      if(!elements.empty() && elements.back().properties.empty())
        in.fail("element " + quote_token(elements.back().name) + " has no property");
      elements.push_back(e);
    }
    else if(t == "property")
    {
      if(elements.empty()) in.fail("'property' before any 'element'");
      Ply_property p;
      t = in.expect_token("the property type");
      if(t == "list")
      {
        p.list = true;
        t = in.expect_token("the list count type");
        if(!ply_type(t, p.count_type)) in.fail(quote_token(t) + " is not a PLY type");
        if(!ply_is_integer(p.count_type)) in.fail("a list count must have an integer type, not " + quote_token(t));
        t = in.expect_token("the list item type");
      }
      if(!ply_type(t, p.type)) in.fail(quote_token(t) + " is not a PLY type");
      p.name = std::string(in.expect_token("the property name"));
      in.expect_end_of_line("the property name");
      for(const Ply_property& other : elements.back().properties)
        if(other.name == p.name) in.fail("a second property " + quote_token(p.name) + " in element " + quote_token(elements.back().name));
      elements.back().properties.push_back(p);
    }
    else in.fail("unknown header line " + quote_token(t) + " (expected element, property, comment or end_header)");
  }
  if(!elements.empty() && elements.back().properties.empty())
    in.fail("element " + quote_token(elements.back().name) + " has no property");
  return h;
}

// Where the surface is in the elements: the vertices' x, y, z and the faces' index lists.
struct Ply_surface_properties
{
  std::uint64_t nv = 0;                 // vertices
  int coordinate_of[3] = {-1, -1, -1};  // property indices of x, y, z in "vertex"
  std::size_t vertex_element = 0, face_element = 0, indices_property = 0;
};

inline Ply_surface_properties find_ply_surface_properties(Input_file& file, const std::vector<Ply_element>& elements)
{
  Ply_surface_properties w;
  w.vertex_element = w.face_element = elements.size();
  std::uint64_t& nv = w.nv;
  int* coordinate_of = w.coordinate_of;
  std::size_t &vertex_element = w.vertex_element, &face_element = w.face_element, &indices_property = w.indices_property;
  for(std::size_t e = 0; e < elements.size(); ++e)
  {
    const Ply_element& el = elements[e];
    if(el.name == "vertex")
    {
      vertex_element = e;
      nv = el.count;
      for(std::size_t p = 0; p < el.properties.size(); ++p)
        for(int k = 0; k < 3; ++k)
          if(el.properties[p].name == std::string(1, char('x' + k)))
          {
            if(el.properties[p].list) file.fail(Error_code::UNREADABLE_FILE, "the vertex property '" + el.properties[p].name + "' is a list");
            coordinate_of[k] = int(p);
          }
      for(int k = 0; k < 3; ++k)
        if(coordinate_of[k] < 0)
          file.fail(Error_code::UNREADABLE_FILE, std::string("the element 'vertex' has no property '") + char('x' + k) + "'");
    }
    else if(el.name == "face")
    {
      face_element = e;
      bool found = false;
      for(std::size_t p = 0; p < el.properties.size(); ++p)
        if(el.properties[p].name == "vertex_indices" || el.properties[p].name == "vertex_index")
        {
          if(!el.properties[p].list || !ply_is_integer(el.properties[p].type))
            file.fail(Error_code::UNREADABLE_FILE, "the face property '" + el.properties[p].name + "' must be a list of integers");
          indices_property = p;
          found = true;
        }
      if(!found) file.fail(Error_code::UNREADABLE_FILE, "the element 'face' has no list property 'vertex_indices'");
    }
  }
  return w;
}

// The counts against the bytes, before anything is allocated: each property takes at least its
// size in binary, two bytes in ASCII.
inline void check_ply_counts(Input_file& file, const std::vector<Ply_element>& elements, bool ascii)
{
  const std::uintmax_t available = file.remaining() + (ascii ? 1 : 0);
  std::uintmax_t used = 0;
  for(const Ply_element& el : elements)
  {
    std::uint64_t least = 0;
    for(const Ply_property& p : el.properties) least += ascii ? 2 : ply_size(p.list ? p.count_type : p.type);
    if(!fits(el.count, least, available - used))
      file.fail(Error_code::UNREADABLE_FILE, "line " + std::to_string(el.line) + ": the header declares " +
                std::to_string(el.count) + " " + quote_token(el.name) + " elements, but the " +
              std::to_string(file.remaining()) + " bytes after the header have room for at most " +
              std::to_string((available - used) / least) + (used > 0 ? " after the elements before it" : "") +
              " (one takes at least " + std::to_string(least) + " bytes)");
    used += el.count * least;
  }
}

// Reads the elements of a PLY file, in header order, into the soup.
class Ply_element_reader
{
public:
  Ply_element_reader(Input_file& file, Line_tokenizer& in, const Ply_header& header, const Ply_surface_properties& where,
                     Polygon_soup_data& soup)
    : file(file), in(in), ascii(header.ascii), big_endian(header.big_endian), where(where), soup(soup)
  {}

  // Element `i` of `el`, the `e`-th element of the header.
  void read(std::size_t e, const Ply_element& el, std::uint64_t i)
  {
    const std::size_t vertex_element = where.vertex_element, face_element = where.face_element;
    const std::size_t indices_property = where.indices_property;
    const int* coordinate_of = where.coordinate_of;
    const std::uint64_t nv = where.nv;
    std::string_view t;
      const std::string which = quote_token(el.name) + " element " + std::to_string(i);
      std::uintmax_t at = file.offset();
      if(ascii && !in.next_line())
        in.fail("the file ends after " + std::to_string(i) + " of the " + std::to_string(el.count) + " " +
                quote_token(el.name) + " elements the header declares");
      // One value of type `type`, `what` naming it; `coordinate` requires a finite number.
      auto value = [&](Ply_type type, const std::string& what, bool coordinate) {
        Ply_value v;
        if(!ascii)
        {
          at = file.offset();
          if(!read_ply_binary(file, type, big_endian, v))
            file.fail_at_byte(at, "the file ends inside " + which + " (" + what + ")");
          return v;
        }
        t = in.expect_token(what + " of " + which);
        if(!ply_is_integer(type))
        {
          if(coordinate) v.real = in.coordinate(t);
          else in.any_number(t);
          return v;
        }
        v.integer = in.signed_integer(t, what);
        std::int64_t low, high;
        ply_range(type, low, high);
        if(v.integer < low || v.integer > high)
          in.fail(what + " " + quote_token(t) + " of " + which + " is out of the range of its type");
        v.real = double(v.integer);
        return v;
      };
      std::vector<std::size_t> polygon;
      for(std::size_t p = 0; p < el.properties.size(); ++p)
      {
        const Ply_property& prop = el.properties[p];
        const bool is_coordinate = e == vertex_element &&
          (int(p) == coordinate_of[0] || int(p) == coordinate_of[1] || int(p) == coordinate_of[2]);
        if(!prop.list)
        {
          const Ply_value v = value(prop.type, "property " + quote_token(prop.name), is_coordinate);
          if(is_coordinate)
            soup.points[std::size_t(i)][int(p) == coordinate_of[0] ? 0 : int(p) == coordinate_of[1] ? 1 : 2] = v.real;
          continue;
        }
        const Ply_value n = value(prop.count_type, "the length of list " + quote_token(prop.name), false);
        const std::uintmax_t list_at = at;
        if(n.integer < 0)
          ascii ? in.fail("list " + quote_token(prop.name) + " of " + which + " has the negative length " + std::to_string(n.integer))
                : file.fail_at_byte(list_at, "list " + quote_token(prop.name) + " of " + which + " has the negative length " +
                                    std::to_string(n.integer));
        const std::uint64_t k = std::uint64_t(n.integer);
        const bool is_indices = e == face_element && p == indices_property;
        if(is_indices && k < 3)
        {
          const std::string what = "face " + std::to_string(i) + " has " + counted(k, "vertex", "vertices") +
                                   ": fewer than three vertices, it has no area";
          ascii ? in.fail(what, Error_code::DEGENERATE_FACES) : file.fail_at_byte(list_at, what, Error_code::DEGENERATE_FACES);
        }
        if(ascii ? in.remaining_tokens() < k : !fits(k, ply_size(prop.type), file.remaining()))
        {
          const std::string what = "list " + quote_token(prop.name) + " of " + which + " declares " + std::to_string(k) +
                                   " items, but the " + (ascii ? std::string("line") : std::string("file")) +
                                   " has only " + std::to_string(ascii ? in.remaining_tokens() : std::size_t(file.remaining() / ply_size(prop.type))) + " more";
          ascii ? in.fail(what) : file.fail_at_byte(list_at, what);
        }
        if(is_indices) polygon.reserve(std::size_t(k));
        for(std::uint64_t c = 0; c < k; ++c)
        {
          const Ply_value item = value(prop.type, "item " + std::to_string(c) + " of list " + quote_token(prop.name), false);
          if(!is_indices) continue;
          if(item.integer < 0 || std::uint64_t(item.integer) >= nv)
          {
            const std::string what = "face " + std::to_string(i) + " refers to vertex " + std::to_string(item.integer) +
                                     ", but the file has " + counted(nv, "vertex", "vertices") + " (indices start at 0)";
            ascii ? in.fail(what) : file.fail_at_byte(at, what);
          }
          polygon.push_back(std::size_t(item.integer));
        }
      }
      if(ascii) in.expect_end_of_line("the properties of " + which);
      if(e == face_element) soup.polygons.push_back(std::move(polygon));
  }

private:
  Input_file& file;
  Line_tokenizer& in;
  const bool ascii, big_endian;
  const Ply_surface_properties& where;
  Polygon_soup_data& soup;
};

inline void read_PLY(Input_file& file, Polygon_soup_data& soup)
{
  soup.format = "PLY";
  Line_tokenizer in(file, '\0');
  const Ply_header header = read_ply_header(file, in);
  const std::vector<Ply_element>& elements = header.elements;
  const bool ascii = header.ascii;
  const Ply_surface_properties where = find_ply_surface_properties(file, elements);
  check_ply_counts(file, elements, ascii);
  const std::size_t vertex_element = where.vertex_element, face_element = where.face_element;
  const std::uint64_t nv = where.nv;
  if(vertex_element < elements.size()) soup.points.resize(std::size_t(nv));
  if(face_element < elements.size()) // a triangle takes at least 4 bytes (uchar count and indices)
    soup.polygons.reserve(std::size_t(std::min<std::uint64_t>(elements[face_element].count, file.remaining() / 4 + 1)));
  Ply_element_reader reader(file, in, header, where, soup);
  for(std::size_t e = 0; e < elements.size(); ++e)
    for(std::uint64_t i = 0; i < elements[e].count; ++i) reader.read(e, elements[e], i);
  std::string_view t;
  if(ascii && in.next_line())
  {
    in.next_token(t);
    in.fail("unexpected " + quote_token(t) + " after the last element the header declares");
  }
  if(!ascii && file.peek() >= 0)
    file.fail_at_byte(file.offset(), std::to_string(file.remaining()) + " bytes follow the last element the header declares");
}

} // namespace internal
} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_INTERNAL_READ_PLY_H
