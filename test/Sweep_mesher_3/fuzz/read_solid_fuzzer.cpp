// A harness for read_solid() on arbitrary bytes: with -fsanitize=fuzzer (clang) it is a libFuzzer
// target, otherwise a program that reads each file named on its command line. The first byte of
// a fuzz input picks the format (its extension: off, obj, stl, ply for 0, 1, 2, 3 modulo 4), the
// rest is the file. Any exception other than a Sweep_error, and any message of more than one line
// or without the file name, is a finding (an abort). The seeds are in corpus/; run by
// scripts/run_sanitizers.sh.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Sweep_mesher_3/Solid_input.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <unistd.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
namespace S3 = CGAL::Sweep_3;

namespace {

// Reads `path`; returns 0 if it was accepted, 1 if refused cleanly; aborts on a finding.
int read_one(const std::string& path, bool verbose)
{
  CGAL::Surface_mesh<K::Point_3> mesh;
  try
  {
    const S3::Solid_input_report r = S3::read_solid(path, mesh);
    if(verbose) std::cout << "accepted: " << r.summary() << "\n";
    return 0;
  }
  catch(const S3::Sweep_error& e)
  {
    const std::string what = e.what();
    if(verbose) std::cout << "refused: " << what << "\n";
    if(what.find('\n') != std::string::npos || what.compare(0, path.size(), path) != 0)
    {
      std::cerr << "finding: the message is not one line starting with the file name: " << what << std::endl;
      std::abort();
    }
    return 1;
  }
  catch(const std::exception& e)
  {
    std::cerr << "finding: " << path << ": an exception other than Sweep_error: " << e.what() << std::endl;
    std::abort();
  }
}

} // namespace

#ifdef SWEEP_MESHER_3_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0) return 0;
  static const char* extensions[] = {"off", "obj", "stl", "ply"};
  const std::string path = "/tmp/sweep_fuzz_" + std::to_string(getpid()) + "." + extensions[data[0] % 4];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  read_one(path, false);
  std::remove(path.c_str());
  return 0;
}
#else
int main(int argc, char** argv)
{
  int accepted = 0, refused = 0;
  for(int i = 1; i < argc; ++i)
    (read_one(argv[i], true) == 0 ? accepted : refused)++;
  std::cout << accepted << " accepted, " << refused << " refused" << std::endl;
  return 0;
}
#endif
