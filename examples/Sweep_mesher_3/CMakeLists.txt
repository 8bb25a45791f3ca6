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
  sweep_write_formats
  sweep_mesh)
foreach(e ${sweep_examples})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${e}.cpp)
    create_single_source_cgal_program(${e}.cpp)
    target_link_libraries(${e} PRIVATE CGAL::Sweep_mesher_3)
  endif()
endforeach()

# The examples' files, read back by VTK (with its Verdict quality) and meshio.
if(BUILD_TESTING AND TEST execution___of__sweep_write_formats)
  find_program(SWEEP_MESHER_3_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT SWEEP_MESHER_3_PYTHON)
    message(FATAL_ERROR "examples: /usr/bin/python3 with meshio and VTK (python3-meshio, python3-vtk9) is required for the tests")
  endif()
  add_test(NAME example_outputs_readback
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_example_outputs.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
  foreach(e ${sweep_examples})
    set_property(TEST execution___of__${e} APPEND PROPERTY FIXTURES_SETUP sweep_example_files)
  endforeach()
  set_tests_properties(example_outputs_readback PROPERTIES
    DEPENDS "execution___of__sweep_elliptic_loft;execution___of__sweep_holed_cap;execution___of__sweep_write_formats;execution___of__sweep_mesh"
    FIXTURES_REQUIRED "sweep_example_files;${PROJECT_NAME}"
    LABELS "${PROJECT_NAME}")
endif()
