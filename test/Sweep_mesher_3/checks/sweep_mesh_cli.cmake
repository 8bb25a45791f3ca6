# sweep_mesh_cli: the command line end to end (refusals, usage errors, a mesh read back by meshio).
if(TARGET sweep_mesh)
  add_test(NAME sweep_mesh_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checks/sweep_mesh_cli.sh $<TARGET_FILE:sweep_mesh>
            ${CMAKE_CURRENT_SOURCE_DIR}/data/solids ${CMAKE_CURRENT_BINARY_DIR}/sweep_mesh_cli_scratch
            ${SWEEP_MESHER_3_PYTHON})
  set_tests_properties(sweep_mesh_cli PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()
