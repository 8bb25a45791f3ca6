// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_INTERNAL_BINARY_BLOCKS_H
#define CGAL_SWEEP_MESHER_3_IO_INTERNAL_BINARY_BLOCKS_H

// Writing numbers as raw bytes in the machine's order, through a buffer so that a large mesh
// is streamed in a few large writes (no second copy of the mesh is built for writing).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Sweep_3 {
namespace IO {
namespace internal {

inline bool is_little_endian()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

class Binary_sink
{
public:
  explicit Binary_sink(std::ostream& os) : os_(os) { buffer_.reserve(capacity); }
  ~Binary_sink() { flush(); }
  Binary_sink(const Binary_sink&) = delete;
  Binary_sink& operator=(const Binary_sink&) = delete;

  template <class T>
  void put(T value)
  {
    if(buffer_.size() + sizeof(T) > capacity) flush();
    const std::size_t at = buffer_.size();
    buffer_.resize(at + sizeof(T));
    std::memcpy(buffer_.data() + at, &value, sizeof(T));
  }

  void flush()
  {
    if(!buffer_.empty()) os_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

private:
  static constexpr std::size_t capacity = 1 << 16;
  std::ostream& os_;
  std::vector<char> buffer_;
};

} // namespace internal
} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_INTERNAL_BINARY_BLOCKS_H
