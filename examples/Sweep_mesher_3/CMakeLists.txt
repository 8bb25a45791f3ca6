# Examples of Sweep_mesher_3. With BUILD_TESTING=ON each one also runs in the test suite.
cmake_minimum_required(VERSION 3.14)
project(Sweep_mesher_3_Examples CXX)

if(NOT TARGET CGAL::Sweep_mesher_3)
  message(FATAL_ERROR "Configure the examples from the package root")
endif()
find_package(CGAL REQUIRED)

set(sweep_examples
  sweep_elliptic_loft
  sweep_holed_cap
  sweep_write_formats)
foreach(e ${sweep_examples})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${e}.cpp)
    create_single_source_cgal_program(${e}.cpp)
    target_link_libraries(${e} PRIVATE CGAL::Sweep_mesher_3)
  endif()
endforeach()
