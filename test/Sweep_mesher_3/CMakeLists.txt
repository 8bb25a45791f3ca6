# Test suite of Sweep_mesher_3, on CGAL's harness: every test_*.cpp becomes
# compilation_of__X and execution___of__X. Build with assertions enabled (no NDEBUG).
cmake_minimum_required(VERSION 3.14)
project(Sweep_mesher_3_Tests CXX)

if(NOT TARGET CGAL::Sweep_mesher_3)
  message(FATAL_ERROR "Configure the tests from the package root with -DBUILD_TESTING=ON")
endif()
find_package(CGAL REQUIRED)

foreach(flags_var CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_RELWITHDEBINFO CMAKE_CXX_FLAGS_MINSIZEREL)
  if(${flags_var} MATCHES "-DNDEBUG")
    message(STATUS "Sweep_mesher_3 tests: removing -DNDEBUG from ${flags_var} so that assertions stay active")
    string(REPLACE "-DNDEBUG" "" ${flags_var} "${${flags_var}}")
  endif()
endforeach()

# Python with Debian's meshio, VTK and gmsh modules, for reading our files back.
find_program(SWEEP_MESHER_3_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

set(sweep_tests
  test_loop_discretization
  test_parametric_affine_map
  test_target_cap_projection
  test_linking_side_mesh
  test_level_affine_map
  test_inner_layers
  test_sweep_mesher
  test_concepts
  test_quality
  test_io
  test_solid_input
  test_sweep_topology
  test_triangle_patch_parameterization
  test_quad_mesh_of_uv_domain
  test_target_cap_smoothing
  test_hexahedral_mesh_optimization
  test_curvature_element_sizes
  test_solid_sweep)
foreach(t ${sweep_tests})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
    create_single_source_cgal_program(${t}.cpp)
    target_link_libraries(${t} PRIVATE CGAL::Sweep_mesher_3)
    if(TARGET CGAL::TBB_support)
      target_link_libraries(${t} PRIVATE CGAL::TBB_support)
    endif()
    target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  endif()
endforeach()
# The paper's solids live with the examples (the harness runs the tests in a copy of this folder).
if(TARGET test_solid_sweep)
  get_filename_component(sweep_paper_data ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/Sweep_mesher_3/data/paper ABSOLUTE)
  target_compile_definitions(test_solid_sweep PRIVATE SWEEP_MESHER_3_PAPER_DATA="${sweep_paper_data}/")
  get_filename_component(sweep_assembly_data ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/Sweep_mesher_3/data/assemblies ABSOLUTE)
  target_compile_definitions(test_solid_sweep PRIVATE SWEEP_MESHER_3_ASSEMBLY_DATA="${sweep_assembly_data}/")
endif()

# Cross-checks with independent readers (meshio, gmsh, VTK's Verdict): tests/*.cmake add them.
file(GLOB sweep_python_checks ${CMAKE_CURRENT_SOURCE_DIR}/checks/*.cmake)
foreach(f ${sweep_python_checks})
  include(${f})
endforeach()
