// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_INTERNAL_INPUT_TOKENIZER_H
#define CGAL_SWEEP_MESHER_3_IO_INTERNAL_INPUT_TOKENIZER_H

// What the surface readers (OFF, OBJ, STL, PLY) share: a file read once, front to back, through
// its stream buffer (a line, or a binary record, in memory at a time); strict parsing of numbers
// and indices; and refusals as one-line Sweep_errors naming the file and the line (or byte).
//
// We read the files ourselves because CGAL 5.5's readers crash on some headers (PLY), accept
// malformed numbers and indices (an index read as a double and cast), allocate what a header
// declares before checking it against the file, and refuse with no word on where or why.

#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace IO {
namespace internal {

/// What a reader delivers: the points and the faces as in the file. Indices are checked against
/// the number of points; anything else is left to `solid_from_polygon_soup()`.
struct Polygon_soup_data
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::string format; ///< "OFF", "OBJ", "STL (ASCII)", "STL (binary)" or "PLY"
  bool points_distinct = false; ///< no two points are equal (the STL readers merge them as they read)
};

/// `token` as a message shows it: quoted, at most 40 characters, control and non-ASCII bytes as
/// `\xNN`, so that a refusal stays one printable line whatever the file holds.
inline std::string quote_token(std::string_view token)
{
  static const char* hex = "0123456789abcdef";
  std::string out = "'";
  for(std::size_t i = 0; i < token.size() && i < 40; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if(c >= 0x20 && c < 0x7f) out += char(c);
    else { out += "\\x"; out += hex[c >> 4]; out += hex[c & 15]; }
  }
  if(token.size() > 40) out += "...";
  return out + "'";
}

/// The file being read, its size and how far it has been read; every refusal goes through it.
class Input_file
{
public:
  Input_file(const std::string& filename, std::uintmax_t size) : name_(filename), size_(size)
  {
    if(!buffer_.open(filename, std::ios::in | std::ios::binary))
      fail(Error_code::UNREADABLE_FILE, "cannot be opened for reading");
  }

  const std::string& name() const { return name_; }
  std::uintmax_t size() const { return size_; }
  std::uintmax_t offset() const { return offset_; }
  /// bytes not read yet (by the size measured before opening)
  std::uintmax_t remaining() const { return offset_ < size_ ? size_ - offset_ : 0; }

  /// the next byte, or -1 at the end of the file
  int get()
  {
    const int c = buffer_.sbumpc();
    if(c == std::char_traits<char>::eof()) return -1;
    ++offset_;
    return c;
  }
  int peek()
  {
    const int c = buffer_.sgetc();
    return c == std::char_traits<char>::eof() ? -1 : c;
  }
  /// reads `n` bytes into `out`; false if the file ends first
  bool read(char* out, std::size_t n)
  {
    const std::streamsize got = buffer_.sgetn(out, std::streamsize(n));
    offset_ += std::uintmax_t(got < 0 ? 0 : got);
    return got == std::streamsize(n);
  }

  [[noreturn]] void fail(Error_code code, const std::string& what) const
  {
    throw Sweep_error(code, name_ + ": " + what);
  }
  [[noreturn]] void fail_at_byte(std::uintmax_t byte, const std::string& what,
                                 Error_code code = Error_code::UNREADABLE_FILE) const
  {
    fail(code, "byte " + std::to_string(byte) + ": " + what);
  }

private:
  std::string name_;
  std::uintmax_t size_;
  std::uintmax_t offset_ = 0;
  std::filebuf buffer_;
};

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

inline std::string lowercase(std::string_view s)
{
  std::string out(s);
  for(char& c : out) if(c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return out;
}

/// The decimal grammar of the text formats: [+-] digits [. digits] [(e|E) [+-] digits], with at
/// least one digit before the exponent. No hexadecimal, no "1.0.0", no "1e", no "nan" or "inf".
inline bool is_decimal_number(std::string_view t)
{
  std::size_t i = 0, n = t.size();
  if(i < n && (t[i] == '+' || t[i] == '-')) ++i;
  std::size_t digits = 0;
  while(i < n && t[i] >= '0' && t[i] <= '9') { ++i; ++digits; }
  if(i < n && t[i] == '.')
  {
    ++i;
    while(i < n && t[i] >= '0' && t[i] <= '9') { ++i; ++digits; }
  }
  if(digits == 0) return false;
  if(i < n && (t[i] == 'e' || t[i] == 'E'))
  {
    ++i;
    if(i < n && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    while(i < n && t[i] >= '0' && t[i] <= '9') { ++i; ++exponent_digits; }
    if(exponent_digits == 0) return false;
  }
  return i == n;
}

/// "nan", "-nan", "inf", "+infinity", "nan(...)", any case: what C's printf writes for non-finite values.
inline bool is_non_finite_word(std::string_view t)
{
  std::string s = lowercase(t);
  if(!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  return s == "nan" || s == "inf" || s == "infinity" || (s.size() > 4 && s.compare(0, 4, "nan(") == 0 && s.back() == ')');
}

/// The value of a token that `is_decimal_number()`; may be infinite when it overflows.
inline double decimal_value(std::string_view t)
{
  const std::string text(t); // strtod needs the terminating NUL
  return std::strtod(text.c_str(), nullptr);
}

/// A text file read one line at a time, split into blank-separated tokens; `comment` (if not
/// NUL) starts a comment that runs to the end of the line. Blank and comment lines are skipped.
class Line_tokenizer
{
public:
  explicit Line_tokenizer(Input_file& file, char comment = '#') : file_(file), comment_(comment) {}

  /// Reads the next line with a token; false at the end of the file.
  bool next_line()
  {
    for(;;)
    {
      line_.clear();
      cursor_ = 0;
      int c = file_.get();
      if(c < 0) return false;
      ++line_number_;
      for(; c >= 0 && c != '\n'; c = file_.get()) line_ += char(c);
      if(comment_ != '\0')
      {
        const std::size_t hash = line_.find(comment_);
        if(hash != std::string::npos) line_.erase(hash);
      }
      skip_blanks();
      if(cursor_ < line_.size()) return true;
    }
  }

  std::size_t line_number() const { return line_number_; }
  Input_file& file() { return file_; }

  /// The next token of the current line; false at its end.
  bool next_token(std::string_view& token)
  {
    skip_blanks();
    if(cursor_ >= line_.size()) return false;
    const std::size_t begin = cursor_;
    while(cursor_ < line_.size() && !is_blank(line_[cursor_])) ++cursor_;
    token = std::string_view(line_).substr(begin, cursor_ - begin);
    return true;
  }
  bool at_end_of_line()
  {
    skip_blanks();
    return cursor_ >= line_.size();
  }
  /// The tokens left on the current line, counted without consuming them.
  std::size_t remaining_tokens() const
  {
    std::size_t n = 0, i = cursor_;
    while(i < line_.size())
    {
      while(i < line_.size() && is_blank(line_[i])) ++i;
      if(i == line_.size()) break;
      ++n;
      while(i < line_.size() && !is_blank(line_[i])) ++i;
    }
    return n;
  }

  [[noreturn]] void fail(const std::string& what, Error_code code = Error_code::UNREADABLE_FILE) const
  {
    file_.fail(code, "line " + std::to_string(line_number_) + ": " + what);
  }

  /// The next token, which `what` names in the message if the line ends before it.
  std::string_view expect_token(const std::string& what)
  {
    std::string_view t;
    if(!next_token(t)) fail("the line ends where " + what + " should be");
    return t;
  }
  /// Refuses anything left on the line, `after` naming what came last.
  void expect_end_of_line(const std::string& after)
  {
    std::string_view t;
    if(next_token(t)) fail("unexpected " + quote_token(t) + " after " + after);
  }

  /// A coordinate: a finite decimal number. "nan", "inf" and overflows are refused with
  /// `Error_code::NON_FINITE_COORDINATE`.
  double coordinate(std::string_view t)
  {
    if(is_non_finite_word(t) || (is_decimal_number(t) && !std::isfinite(decimal_value(t))))
      file_.fail(Error_code::NON_FINITE_COORDINATE,
                 "line " + std::to_string(line_number_) + " has the non-finite number " + quote_token(t) +
                 "; every coordinate must be a finite number. Fix or remove that vertex");
    if(!is_decimal_number(t)) fail(quote_token(t) + " is not a number");
    return decimal_value(t);
  }
  /// A number whose value is not used (a normal, a colour): decimal, or a non-finite word.
  void any_number(std::string_view t)
  {
    if(!is_decimal_number(t) && !is_non_finite_word(t)) fail(quote_token(t) + " is not a number");
  }
  /// A non-negative integer of at most 19 digits' worth; `what` names it in messages.
  std::uint64_t unsigned_integer(std::string_view t, const std::string& what)
  {
    if(!t.empty() && t[0] == '-' && t.size() > 1 && t.find_first_not_of("0123456789", 1) == std::string_view::npos)
      fail(what + " " + quote_token(t) + " is negative");
    std::size_t i = (!t.empty() && t[0] == '+') ? 1 : 0;
    if(i == t.size() || t.find_first_not_of("0123456789", i) != std::string_view::npos)
      fail(quote_token(t) + " is not " + what + " (a non-negative integer)");
    std::uint64_t value = 0;
    for(; i < t.size(); ++i)
    {
      const std::uint64_t digit = std::uint64_t(t[i] - '0');
      if(value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10)
        fail(what + " " + quote_token(t) + " is too large");
      value = value * 10 + digit;
    }
    return value;
  }
  /// An integer that may be negative, in [-2^63, 2^63).
  std::int64_t signed_integer(std::string_view t, const std::string& what)
  {
    const bool negative = !t.empty() && t[0] == '-';
    const std::string_view digits = negative ? t.substr(1) : t;
    if(digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos)
      fail(quote_token(t) + " is not " + what + " (an integer)");
    std::uint64_t value = 0;
    for(char ch : digits)
    {
      const std::uint64_t digit = std::uint64_t(ch - '0');
      if(value > ((std::uint64_t(1) << 63) - digit) / 10) fail(what + " " + quote_token(t) + " is out of range");
      value = value * 10 + digit;
    }
    if(value > (std::uint64_t(1) << 63) - (negative ? 0 : 1)) fail(what + " " + quote_token(t) + " is out of range");
    return negative ? std::int64_t(0 - value) : std::int64_t(value);
  }

private:
  void skip_blanks()
  {
    while(cursor_ < line_.size() && is_blank(line_[cursor_])) ++cursor_;
  }

  Input_file& file_;
  char comment_;
  std::string line_;
  std::size_t cursor_ = 0;
  std::size_t line_number_ = 0;
};

/// Whether `count` items of at least `bytes_each` bytes fit in
/// `available` bytes, without overflowing.
inline bool fits(std::uint64_t count, std::uint64_t bytes_each, std::uintmax_t available)
{
  return bytes_each == 0 || count <= available / bytes_each;
}

/// "vertex" or "vertices" with the count.
inline std::string counted(std::uint64_t n, const char* singular, const char* plural)
{
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

} // namespace internal
} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_INTERNAL_INPUT_TOKENIZER_H
