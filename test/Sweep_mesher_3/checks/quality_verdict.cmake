# Cross-check of Hexahedron_quality.h against VTK's Verdict (vtkMeshQuality):
# test_quality writes quality_samples.txt in the harness working directory, then
# quality_verdict.py recomputes every value with VTK and compares.
if(NOT TEST execution___of__test_quality)
  return()
endif()

if(NOT SWEEP_MESHER_3_PYTHON)
  message(FATAL_ERROR
    "Sweep_mesher_3 tests: no python3 found in /usr/bin (SWEEP_MESHER_3_PYTHON). The quality "
    "cross-check needs Debian's python3 with VTK 9 (apt-get install python3 python3-vtk9), "
    "or pass -DSWEEP_MESHER_3_PYTHON=/path/to/python3 with the vtk module.")
endif()
execute_process(COMMAND ${SWEEP_MESHER_3_PYTHON} -c "import vtkmodules.vtkFiltersVerdict"
                RESULT_VARIABLE sweep_vtk_result OUTPUT_QUIET ERROR_QUIET)
if(NOT sweep_vtk_result EQUAL 0)
  message(FATAL_ERROR
    "Sweep_mesher_3 tests: ${SWEEP_MESHER_3_PYTHON} cannot import VTK (vtkmodules.vtkFiltersVerdict). "
    "Install python3-vtk9 or pass -DSWEEP_MESHER_3_PYTHON=/path/to/python3 with the vtk module.")
endif()

add_test(NAME quality_verdict_crosscheck
         COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/quality_verdict.py
                 quality_samples.txt)
# Same working directory as CGAL's harness (a copy of the source folder, made by the
# ${PROJECT_NAME}_SetupFixture test and removed by ${PROJECT_NAME}_CleanupFixture).
set_property(TEST execution___of__test_quality APPEND PROPERTY FIXTURES_SETUP sweep_quality_samples)
set_tests_properties(quality_verdict_crosscheck PROPERTIES
  DEPENDS execution___of__test_quality
  FIXTURES_REQUIRED "${PROJECT_NAME};sweep_quality_samples"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/__exec_test_dir
  LABELS "${PROJECT_NAME}")
