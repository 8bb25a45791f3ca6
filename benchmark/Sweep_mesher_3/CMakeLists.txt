# Benchmarks of Sweep_mesher_3 (Google Benchmark). Configure from the package root with
# -DSWEEP_MESHER_3_BUILD_BENCHMARKS=ON; run_benchmarks.sh builds, runs and writes RESULTS.md.
cmake_minimum_required(VERSION 3.14)
project(Sweep_mesher_3_Benchmarks CXX)

if(NOT TARGET CGAL::Sweep_mesher_3)
  message(FATAL_ERROR "Configure the benchmarks from the package root with -DSWEEP_MESHER_3_BUILD_BENCHMARKS=ON")
endif()
find_package(benchmark REQUIRED)

if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(WARNING "Sweep_mesher_3 benchmarks: CMAKE_BUILD_TYPE is '${CMAKE_BUILD_TYPE}'; "
                  "figures are only meaningful with -DCMAKE_BUILD_TYPE=Release")
endif()

# Release flags of CMake are -O3 -DNDEBUG; keep them explicit for these targets whatever the
# build type, so that CGAL_precondition and Eigen's assertions are compiled away.
add_executable(bench_layers bench_layers.cpp)
target_link_libraries(bench_layers PRIVATE CGAL::Sweep_mesher_3 benchmark::benchmark)
target_compile_options(bench_layers PRIVATE -O3)
target_compile_definitions(bench_layers PRIVATE NDEBUG)

# Before/after comparisons: the same program built against other versions of some headers
# (run_benchmarks.sh puts those of a git revision in this directory), searched first.
set(SWEEP_MESHER_3_BENCH_REFERENCE_INCLUDE "" CACHE PATH
    "Directory with CGAL/Sweep_mesher_3/*.h overriding the package's headers in bench_layers_reference")
if(SWEEP_MESHER_3_BENCH_REFERENCE_INCLUDE)
  add_executable(bench_layers_reference bench_layers.cpp)
  target_include_directories(bench_layers_reference BEFORE PRIVATE ${SWEEP_MESHER_3_BENCH_REFERENCE_INCLUDE})
  target_link_libraries(bench_layers_reference PRIVATE CGAL::Sweep_mesher_3 benchmark::benchmark)
  target_compile_options(bench_layers_reference PRIVATE -O3)
  target_compile_definitions(bench_layers_reference PRIVATE NDEBUG)
endif()

# The C++ side of the cap mesher comparison with Gmsh (compare_cap_mesher_with_gmsh.py).
add_executable(cap_mesher_tool cap_mesher_tool.cpp)
target_link_libraries(cap_mesher_tool PRIVATE CGAL::Sweep_mesher_3)
target_compile_options(cap_mesher_tool PRIVATE -O3)
target_compile_definitions(cap_mesher_tool PRIVATE NDEBUG)

# The C++ side of the target cap projection comparison (compare_projection_with_aabb.py).
add_executable(projection_tool projection_tool.cpp)
target_link_libraries(projection_tool PRIVATE CGAL::Sweep_mesher_3)
target_compile_options(projection_tool PRIVATE -O3)
target_compile_definitions(projection_tool PRIVATE NDEBUG)
