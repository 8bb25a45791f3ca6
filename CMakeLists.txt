# Sweep_mesher_3: header-only CGAL-style package for all-hexahedral sweep meshing.
cmake_minimum_required(VERSION 3.14)
project(Sweep_mesher_3 VERSION 0.1.0 LANGUAGES CXX)

if(PROJECT_IS_TOP_LEVEL OR CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(SWEEP_MESHER_3_TOP_LEVEL ON)
else()
  set(SWEEP_MESHER_3_TOP_LEVEL OFF)
endif()

option(SWEEP_MESHER_3_BUILD_EXAMPLES "Build the examples and the sweep_mesh program" ${SWEEP_MESHER_3_TOP_LEVEL})
option(SWEEP_MESHER_3_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(SWEEP_MESHER_3_WITH_VTK "sweep_mesh --picture: offscreen PNG pictures with VTK 9 (libvtk9-dev)" OFF)
option(BUILD_TESTING "Build the test suite (CGAL test harness)" OFF)
option(SWEEP_MESHER_3_WITH_TBB "Run the parallel stages of the examples and tests with TBB (libtbb-dev)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
# The package's parallel stages use TBB when the program links CGAL::TBB_support (as CGAL's own
# parallel algorithms do); the examples, the tests and sweep_mesh link it unless this is OFF.
if(SWEEP_MESHER_3_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(NOT TARGET CGAL::TBB_support)
    message(FATAL_ERROR "SWEEP_MESHER_3_WITH_TBB=ON needs TBB (Debian: apt-get install libtbb-dev, or "
      "bash scripts/install_dependencies.sh); -DSWEEP_MESHER_3_WITH_TBB=OFF builds one-thread programs")
  endif()
endif()

add_library(Sweep_mesher_3 INTERFACE)
add_library(CGAL::Sweep_mesher_3 ALIAS Sweep_mesher_3)
target_include_directories(Sweep_mesher_3 INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Sweep_mesher_3 INTERFACE CGAL::CGAL Eigen3::Eigen)
target_compile_features(Sweep_mesher_3 INTERFACE cxx_std_17)

# Installation: headers + a package config for find_package(Sweep_mesher_3).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Sweep_mesher_3 EXPORT Sweep_mesher_3Targets)
install(EXPORT Sweep_mesher_3Targets NAMESPACE CGAL::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Sweep_mesher_3)
configure_package_config_file(cmake/Sweep_mesher_3Config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Sweep_mesher_3Config.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Sweep_mesher_3)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Sweep_mesher_3ConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Sweep_mesher_3Config.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Sweep_mesher_3ConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Sweep_mesher_3)

if(SWEEP_MESHER_3_BUILD_EXAMPLES)
  add_subdirectory(examples/Sweep_mesher_3)
endif()
if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(test/Sweep_mesher_3)
endif()
if(SWEEP_MESHER_3_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Sweep_mesher_3)
endif()
