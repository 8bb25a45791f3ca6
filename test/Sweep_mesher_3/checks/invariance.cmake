# invariance: every bundled OFF solid (the test solids, the paper's examples with their
# arguments, the CAD parts) scaled by 1e-6 and 1e6 and translated by 1e9 through sweep_mesh: the
# same exit code and message, hexahedra, vertices, cap quadrilaterals, layers and element size,
# the minimum and mean scaled Jacobian within 1e-6 (1e-5 at 1e9, where the written nodes are
# rounded to 6e-8), and the mesh moved with the solid (issue 15, item 3).
if(TARGET sweep_mesh)
  add_test(NAME invariance
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/invariance.py --sweep-mesh $<TARGET_FILE:sweep_mesh>)
  set_tests_properties(invariance PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()
