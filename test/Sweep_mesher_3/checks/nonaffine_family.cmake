# nonaffine_family: cases of the randomized non-affine family (nonaffine_family.py, made with
# Gmsh's OCC kernel) through sweep_mesh at its defaults, read back by VTK: exit 0, no inverted
# hexahedron, minimum scaled Jacobian >= 0.3, mesh volume within 1 % of the CAD volume
# (run_nonaffine_family.py --check). One case of each kind that meets these today (an ellipse
# loft, a helical pipe, a square-to-round duct, a convex-to-concave loft, a moving hole), and
# three that the session 8 changes made meet them: 55 (an ellipse loft whose source cap had a
# single quad at a 156-degree node, 0.095 before), 77 (a square duct to a circle: two quads at
# each corner, 0.124 before) and 102 (a star loft meshed after the retry with its band's nodes
# paired closest in space, 119 inverted before), and 178 (the thinnest-looking helical pipe,
# diameter 1/13 of its box diagonal: 1.24 % short of its volume before the default size could
# fall below a quarter of the diagonal / 30, 0.78 % since). A regression guard, not the issue's
# whole family (benchmark/Sweep_mesher_3/RESULTS.md has that).
#
# nonaffine_family_at_half: five cases that the session 12 changes lifted to a minimum of 0.5
# (asserted at 0.5): 54 (a star loft, 61 inverted before: meshed with the caps swapped), 14 (a
# six-lobed star lofted to an ellipse, 0.163: the caps swapped), 60 (a star loft, 31 inverted),
# 109 (an ellipse loft, 0.124: its worst cell sat on the fixed target cap) and 147 (a moving
# hole, 0.155: the same), the last two raised by the target cap's nodes sliding in the
# optimization.
if(TARGET sweep_mesh)
  add_test(NAME nonaffine_family
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/../../benchmark/Sweep_mesher_3/run_nonaffine_family.py
            --sweep-mesh $<TARGET_FILE:sweep_mesh> --indices 1,4,5,8,21,55,77,102,178 --jobs 1 --check)
  set_tests_properties(nonaffine_family PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
  add_test(NAME nonaffine_family_at_half
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/../../benchmark/Sweep_mesher_3/run_nonaffine_family.py
            --sweep-mesh $<TARGET_FILE:sweep_mesh> --indices 14,54,60,109,147 --jobs 1 --check --min-scaled-jacobian 0.5)
  set_tests_properties(nonaffine_family_at_half PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()
