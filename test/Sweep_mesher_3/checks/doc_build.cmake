# documentation_builds_without_warnings: plain doxygen on doc/Sweep_mesher_3, zero warnings.
find_program(SWEEP_MESHER_3_DOXYGEN doxygen)
if(NOT SWEEP_MESHER_3_DOXYGEN)
  message(FATAL_ERROR "doxygen is required by the test suite (Debian: doxygen)")
endif()
add_test(NAME documentation_builds_without_warnings
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../../doc/Sweep_mesher_3/build_doc.sh)
set_tests_properties(documentation_builds_without_warnings PROPERTIES LABELS "${PROJECT_NAME}")
