# Examples of Sweep_mesher_3. With BUILD_TESTING=ON each one also runs in the test suite.
cmake_minimum_required(VERSION 3.14)
project(Sweep_mesher_3_Examples CXX)

if(NOT TARGET CGAL::Sweep_mesher_3)
  message(FATAL_ERROR "Configure the examples from the package root")
endif()
find_package(CGAL REQUIRED)

set(sweep_examples
  sweep_solid
  sweep_elliptic_loft
  sweep_holed_cap
  sweep_write_formats
  sweep_assembly
  smooth_target_cap
  sweep_mesh)
foreach(e ${sweep_examples})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${e}.cpp)
    create_single_source_cgal_program(${e}.cpp)
    target_link_libraries(${e} PRIVATE CGAL::Sweep_mesher_3)
    if(TARGET CGAL::TBB_support)
      target_link_libraries(${e} PRIVATE CGAL::TBB_support)
    endif()
  endif()
endforeach()

# The tests read the examples' files back with Python (meshio, VTK with its Verdict quality).
if(BUILD_TESTING)
  find_program(SWEEP_MESHER_3_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT SWEEP_MESHER_3_PYTHON)
    message(FATAL_ERROR "examples: the tests need /usr/bin/python3 with meshio and VTK (python3-meshio, python3-vtk9)")
  endif()
endif()
set(sweep_test_solids ${CMAKE_CURRENT_SOURCE_DIR}/../../test/Sweep_mesher_3/data/solids)

if(BUILD_TESTING AND TEST execution___of__sweep_write_formats)
  add_test(NAME example_outputs_readback
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_example_outputs.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
  foreach(e ${sweep_examples})
    set_property(TEST execution___of__${e} APPEND PROPERTY FIXTURES_SETUP sweep_example_files)
  endforeach()
  set_tests_properties(example_outputs_readback PROPERTIES
    DEPENDS "execution___of__sweep_solid;execution___of__sweep_elliptic_loft;execution___of__sweep_holed_cap;execution___of__sweep_write_formats;execution___of__sweep_assembly;execution___of__smooth_target_cap;execution___of__sweep_mesh"
    FIXTURES_REQUIRED "sweep_example_files;${PROJECT_NAME}"
    LABELS "${PROJECT_NAME}")
endif()

# sweep_mesh --picture: an optional VTK renderer, in a static library of its own so that VTK's
# headers and CGAL's never share a translation unit and the package keeps its three dependencies.
if(SWEEP_MESHER_3_WITH_VTK AND TARGET sweep_mesh)
  set(sweep_picture_vtk_components
    CommonCore CommonDataModel FiltersCore FiltersGeometry IOImage
    RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType)
  find_package(VTK 9 QUIET COMPONENTS ${sweep_picture_vtk_components})
  if(NOT VTK_FOUND)
    string(REPLACE ";" " " sweep_picture_vtk_components "${sweep_picture_vtk_components}")
    message(FATAL_ERROR "SWEEP_MESHER_3_WITH_VTK=ON needs VTK 9 with ${sweep_picture_vtk_components} "
      "(Debian: apt-get install libvtk9-dev, or bash scripts/install_dependencies.sh --with-pictures). "
      "${VTK_NOT_FOUND_MESSAGE}")
  endif()
  # Debian's VTK renders through X11; the renderer checks the display before VTK would abort.
  find_package(X11)
  if(NOT X11_FOUND)
    message(FATAL_ERROR "SWEEP_MESHER_3_WITH_VTK=ON needs Xlib (Debian: libx11-dev)")
  endif()
  add_library(sweep_mesh_picture STATIC picture/Hex_mesh_picture.cpp)
  target_include_directories(sweep_mesh_picture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/picture)
  target_compile_features(sweep_mesh_picture PUBLIC cxx_std_17)
  target_link_libraries(sweep_mesh_picture PRIVATE ${VTK_LIBRARIES} X11::X11)
  vtk_module_autoinit(TARGETS sweep_mesh_picture MODULES ${VTK_LIBRARIES})
  target_link_libraries(sweep_mesh PRIVATE sweep_mesh_picture)
  target_compile_definitions(sweep_mesh PRIVATE SWEEP_MESHER_3_WITH_VTK=1)
endif()

if(BUILD_TESTING AND TEST execution___of__sweep_mesh)
  if(SWEEP_MESHER_3_WITH_VTK)
    find_program(SWEEP_MESHER_3_XVFB_RUN xvfb-run)
    if(NOT SWEEP_MESHER_3_XVFB_RUN)
      message(FATAL_ERROR "the picture tests run sweep_mesh under xvfb-run (Debian: xvfb and xauth, "
        "or bash scripts/install_dependencies.sh --with-pictures)")
    endif()
    # The L-shaped prism: small (a second or so), and its layers are easy to see.
    add_test(NAME sweep_mesh_picture
      COMMAND ${SWEEP_MESHER_3_XVFB_RUN} -a -e /dev/stderr $<TARGET_FILE:sweep_mesh>
              ${sweep_test_solids}/l_shaped_prism.off --size 0.25
              -o picture.vtu --picture picture.png --picture-cut --quiet
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
    add_test(NAME sweep_mesh_picture_readback
      COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_picture.py picture.png
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
    # The surface alone, at another size: no scaled Jacobian colors then.
    add_test(NAME sweep_mesh_picture_surface
      COMMAND ${SWEEP_MESHER_3_XVFB_RUN} -a -e /dev/stderr $<TARGET_FILE:sweep_mesh>
              ${sweep_test_solids}/l_shaped_prism.off --size 0.25
              -o picture_surface.vtu --picture picture_surface.png --picture-size 640x480 --quiet
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
    add_test(NAME sweep_mesh_picture_surface_readback
      COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_picture.py picture_surface.png
              --width 640 --height 480 --no-cut
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
    # An assembly (the plate and its pins), its boundary colored by part.
    set(sweep_pins ${CMAKE_CURRENT_SOURCE_DIR}/data/assemblies/pins_on_plate)
    add_test(NAME sweep_mesh_picture_assembly
      COMMAND ${SWEEP_MESHER_3_XVFB_RUN} -a -e /dev/stderr $<TARGET_FILE:sweep_mesh>
              ${sweep_pins}/part1.off ${sweep_pins}/part2.off ${sweep_pins}/part3.off
              -o picture_assembly.vtu --picture picture_assembly.png --picture-size 640x480 --quiet
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
    add_test(NAME sweep_mesh_picture_assembly_readback
      COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_picture.py picture_assembly.png
              --width 640 --height 480 --blocks
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
    add_test(NAME sweep_mesh_picture_without_display
      COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_picture.py --without-display
              $<TARGET_FILE:sweep_mesh> ${sweep_test_solids}/l_shaped_prism.off
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
    # xvfb-run -a picks a free display by its lock file: two at once can pick the same one.
    set_tests_properties(sweep_mesh_picture sweep_mesh_picture_surface sweep_mesh_picture_assembly PROPERTIES RESOURCE_LOCK xvfb_run)
    set_tests_properties(sweep_mesh_picture_assembly PROPERTIES FIXTURES_SETUP sweep_mesh_picture_assembly_file)
    set_tests_properties(sweep_mesh_picture_assembly_readback PROPERTIES FIXTURES_REQUIRED "sweep_mesh_picture_assembly_file")
    set_tests_properties(sweep_mesh_picture PROPERTIES FIXTURES_SETUP sweep_mesh_picture_file)
    set_tests_properties(sweep_mesh_picture_readback PROPERTIES FIXTURES_REQUIRED "sweep_mesh_picture_file")
    set_tests_properties(sweep_mesh_picture_surface PROPERTIES FIXTURES_SETUP sweep_mesh_picture_surface_file)
    set_tests_properties(sweep_mesh_picture_surface_readback PROPERTIES
      FIXTURES_REQUIRED "sweep_mesh_picture_surface_file")
    set(sweep_picture_tests sweep_mesh_picture sweep_mesh_picture_readback sweep_mesh_picture_surface
      sweep_mesh_picture_surface_readback sweep_mesh_picture_assembly sweep_mesh_picture_assembly_readback
      sweep_mesh_picture_without_display)
  else()
    add_test(NAME sweep_mesh_picture_needs_vtk
      COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_picture.py --without-vtk
              $<TARGET_FILE:sweep_mesh> ${sweep_test_solids}/l_shaped_prism.off
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
    set(sweep_picture_tests sweep_mesh_picture_needs_vtk)
  endif()
  set_property(TEST ${sweep_picture_tests} APPEND PROPERTY FIXTURES_REQUIRED "sweep_mesh;${PROJECT_NAME}")
  set_property(TEST ${sweep_picture_tests} APPEND PROPERTY LABELS "${PROJECT_NAME}")
endif()
