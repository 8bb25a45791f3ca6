# paper_examples: the paper's examples 1-7 through sweep_mesh at the paper's element counts,
# read back and measured by VTK (run_paper_examples.py --check: 0 inverted, counts within 25%,
# min scaled Jacobian floors and target smoothing as examples.json expects).
if(TARGET sweep_mesh)
  add_test(NAME paper_examples
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/Sweep_mesher_3/run_paper_examples.py
            --sweep-mesh $<TARGET_FILE:sweep_mesh> --check)
  set_tests_properties(paper_examples PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()
