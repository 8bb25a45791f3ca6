// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SWEEP_MESHER_3_IO_INTERNAL_ATOMIC_OUTPUT_FILE_H
#define CGAL_SWEEP_MESHER_3_IO_INTERNAL_ATOMIC_OUTPUT_FILE_H

#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/Sweep_error.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <random>
#include <string>
#include <system_error>

namespace CGAL {
namespace Sweep_3 {
namespace IO {
namespace internal {

/// The exception every writer throws: the message names the file, then the cause.
inline Sweep_error output_error(const std::string& filename, const std::string& cause)
{
  return Sweep_error(Error_code::IO_ERROR, "cannot write '" + filename + "': " + cause);
}

/// Writes a file so that readers never see it half written: the content goes to a temporary
/// file in the destination's directory (so that the final rename stays on one file system and
/// is atomic), which replaces the destination only in `commit()`. If `commit()` is not reached
/// (an exception, a failed stream), the temporary is removed and an existing destination is
/// left untouched.
class Atomic_output_file
{
public:
  explicit Atomic_output_file(const std::string& destination)
    : destination_(destination)
  {
    namespace fs = std::filesystem;
    const fs::path destination_path(destination);
    if(destination.empty() || !destination_path.has_filename())
      throw output_error(destination, "the path does not name a file");

    const fs::path directory = destination_path.parent_path();
    std::error_code ec;
    if(!directory.empty() && !fs::is_directory(directory, ec))
      throw output_error(destination, "the directory '" + directory.string() + "' does not exist");

    temporary_ = unused_temporary_path(destination_path);
    errno = 0;
    stream_.open(temporary_, std::ios::out | std::ios::trunc | std::ios::binary); // binary: no newline translation
    if(!stream_.is_open())
      throw output_error(destination, "cannot create the temporary file '" + temporary_.string() +
                                      "'" + errno_suffix(errno));

    // Files must not depend on the global locale (decimal commas, digit grouping), and
    // doubles must survive the text round trip exactly.
    stream_.imbue(std::locale::classic());
    stream_.precision(std::numeric_limits<double>::max_digits10);
  }

  Atomic_output_file(const Atomic_output_file&) = delete;
  Atomic_output_file& operator=(const Atomic_output_file&) = delete;

  ~Atomic_output_file()
  {
    if(!committed_)
      discard();
  }

  std::ostream& stream() { return stream_; }
  const std::string& destination() const { return destination_; }

  /// Flushes and closes the temporary, then renames it onto the destination.
  /// Throws `Sweep_error(IO_ERROR)` (after removing the temporary) on any failure.
  void commit()
  {
    CGAL_precondition(!committed_);
    errno = 0;
    stream_.flush();
    if(!stream_.good())
    {
      const int saved_errno = errno;
      discard();
      throw output_error(destination_, "writing failed" + errno_suffix(saved_errno));
    }
    errno = 0;
    stream_.close();
    if(stream_.fail())
    {
      const int saved_errno = errno;
      discard();
      throw output_error(destination_, "closing the file failed" + errno_suffix(saved_errno));
    }

    // std::filesystem::rename replaces an existing destination on every platform
    // (std::rename does not on Windows).
    std::error_code ec;
    std::filesystem::rename(temporary_, std::filesystem::path(destination_), ec);
    if(ec)
    {
      discard();
      throw output_error(destination_, "cannot move the temporary file onto it (" + ec.message() + ")");
    }
    committed_ = true;
  }

private:
  static std::string errno_suffix(int error_number)
  {
    return error_number != 0 ? std::string(" (") + std::strerror(error_number) + ")" : std::string();
  }

  // A name that no other writer (thread or process) is likely to pick at the same time.
  static std::filesystem::path unused_temporary_path(const std::filesystem::path& destination)
  {
    static std::atomic<unsigned long> counter(0);
    std::random_device device;
    std::mt19937_64 generator(static_cast<unsigned long long>(device()) ^
                              static_cast<unsigned long long>(
                                std::chrono::steady_clock::now().time_since_epoch().count()) ^
                              (counter.fetch_add(1) << 32));
    std::error_code ec;
    for(int attempt = 0; ; ++attempt)
    {
      std::filesystem::path candidate = destination;
      candidate += ".tmp-" + std::to_string(generator() % 100000000ull);
      if(!std::filesystem::exists(candidate, ec) || attempt == 16)
        return candidate;
    }
  }

  void discard() noexcept
  {
    if(stream_.is_open())
      stream_.close();
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }

  std::string destination_;
  std::filesystem::path temporary_;
  std::ofstream stream_;
  bool committed_ = false;
};

/// Checks what would make a written file unreadable: out-of-range vertex indices and
/// non-finite coordinates. Throws `Sweep_error(IO_ERROR)` naming the file and the culprit.
template <class Point_3>
void check_mesh_for_output(const Hexahedral_mesh_3<Point_3>& mesh, const std::string& filename)
{
  const std::size_t n = mesh.number_of_vertices();
  for(std::size_t v = 0; v < n; ++v)
  {
    const Point_3& p = mesh.point(v);
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
      throw output_error(filename, "vertex " + std::to_string(v) + " has a non-finite coordinate");
  }
  for(std::size_t h = 0; h < mesh.number_of_hexahedra(); ++h)
    for(std::size_t v : mesh.hexahedra()[h])
      if(v >= n)
        throw output_error(filename, "hexahedron " + std::to_string(h) + " refers to vertex " +
                                     std::to_string(v) + " but the mesh has " + std::to_string(n) +
                                     " vertices");
  for(std::size_t q = 0; q < mesh.boundary_quads().size(); ++q)
    for(std::size_t v : mesh.boundary_quads()[q].vertices)
      if(v >= n)
        throw output_error(filename, "boundary quadrilateral " + std::to_string(q) +
                                     " refers to vertex " + std::to_string(v) + " but the mesh has " +
                                     std::to_string(n) + " vertices");
  const auto& blocks = mesh.block_ids();
  if(!blocks.empty() && blocks.size() != mesh.number_of_hexahedra())
    throw output_error(filename, "the mesh has " + std::to_string(blocks.size()) + " block ids for " +
                                   std::to_string(mesh.number_of_hexahedra()) + " hexahedra");
  for(std::size_t h = 0; h < blocks.size(); ++h)
    if(blocks[h] == 0 || blocks[h] > std::size_t(2147483647))
      throw output_error(filename, "hexahedron " + std::to_string(h) + " has block id " + std::to_string(blocks[h]) +
                                     "; block ids start at 1");
}

} // namespace internal
} // namespace IO
} // namespace Sweep_3
} // namespace CGAL

#endif // CGAL_SWEEP_MESHER_3_IO_INTERNAL_ATOMIC_OUTPUT_FILE_H
