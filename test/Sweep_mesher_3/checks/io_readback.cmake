# io_readback: reads the files written by test_io back with meshio and the gmsh Python API
# and compares them with io_box_expected.txt. Included by ../CMakeLists.txt.
if(NOT TEST execution___of__test_io)
  return() # test_io.cpp absent: nothing to read back
endif()

if(NOT SWEEP_MESHER_3_PYTHON)
  message(FATAL_ERROR
    "io_readback: no Python interpreter found (SWEEP_MESHER_3_PYTHON). The readback checks are "
    "required: install python3 with meshio and gmsh (Debian: python3-meshio python3-gmsh) or "
    "pass -DSWEEP_MESHER_3_PYTHON=/path/to/python3")
endif()

execute_process(COMMAND ${SWEEP_MESHER_3_PYTHON} -c "import meshio, gmsh, numpy"
  RESULT_VARIABLE sweep_io_python_modules_missing OUTPUT_QUIET ERROR_VARIABLE sweep_io_python_error)
if(sweep_io_python_modules_missing)
  message(FATAL_ERROR
    "io_readback: ${SWEEP_MESHER_3_PYTHON} cannot import meshio, gmsh and numpy (Debian: "
    "python3-meshio python3-gmsh); these readback checks are required.\n${sweep_io_python_error}")
endif()

add_test(NAME io_readback
  COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/io_readback.py io_box
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
# DEPENDS orders the tests; the fixtures also pull test_io in when only io_readback is
# selected, skip io_readback when test_io fails, and keep CGAL's cleanup of __exec_test_dir
# (fixture ${PROJECT_NAME}) until io_readback has run.
add_test(NAME io_readback_binary
  COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/io_readback.py io_box_binary
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir)
set_property(TEST execution___of__test_io APPEND PROPERTY FIXTURES_SETUP sweep_io_files)
set_tests_properties(io_readback_binary PROPERTIES
  DEPENDS execution___of__test_io
  FIXTURES_REQUIRED "sweep_io_files;${PROJECT_NAME}"
  LABELS "${PROJECT_NAME}")
set_tests_properties(io_readback PROPERTIES
  DEPENDS execution___of__test_io
  FIXTURES_REQUIRED "sweep_io_files;${PROJECT_NAME}"
  LABELS "${PROJECT_NAME}")
