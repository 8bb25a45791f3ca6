# cad_parts: the bundled real-looking CAD parts (data/cad_parts, made by make_cad_parts.py with
# Gmsh's OCC kernel: fillets, chamfers, grooves, stacked side faces) through sweep_mesh at its
# defaults, read back by VTK: each sweepable part exits 0 with no inverted hexahedron, minimum
# scaled Jacobian >= 0.2, volume within 3 % and its boundary on the input; each part that is not
# one-to-one sweepable (a stepped pin, a headed bolt, a filleted knob) exits 1 with its reason in
# one line and writes nothing.
if(TARGET sweep_mesh)
  add_test(NAME cad_parts
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/cad_parts.py --sweep-mesh $<TARGET_FILE:sweep_mesh>)
  set_tests_properties(cad_parts PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()

# cad_parts_float_stl and cad_parts_float_stl_far: the same parts written as binary STL of 32-bit
# floats, as a CAD system exports them, at the origin (coordinates rounded to 6e-8 of their size)
# and 1000 along every axis (1.5e-5 of a part of size 4), with the same expectations.
if(TARGET sweep_mesh)
  add_test(NAME cad_parts_float_stl
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/cad_parts.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --float-stl 0)
  add_test(NAME cad_parts_float_stl_far
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/cad_parts.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --float-stl 1000)
  set_tests_properties(cad_parts_float_stl cad_parts_float_stl_far PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()
