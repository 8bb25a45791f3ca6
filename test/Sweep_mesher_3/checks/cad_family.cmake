# cad_family: cases of the randomized family of CAD parts (cad_family.py, made with Gmsh's OCC
# kernel: filleted and chamfered blocks, extruded profiles, holed plates, rings, grooved shafts,
# nuts, and parts that are not one-to-one sweepable) through sweep_mesh at its defaults, read back
# by VTK: each sweepable part exits 0 with no inverted hexahedron, a minimum scaled Jacobian of at
# least 0.2 and its volume within 3 %; each part that is not sweepable exits 1 and writes nothing
# (run_nonaffine_family.py --family cad --check). Cases 36 and 57 are extruded profiles with one
# sharp vertical edge among filleted ones (their side is one face round a crease, cut along it for
# its parameterization; refused before session 15), 28 a box with filleted top edges (swept from a
# wall to its top with 44 % of its volume before; now bottom to top, its walls' borders cut at
# their corners), 150 a ring whose top fillet makes its top and outer wall one face at sharp edges
# (swept from its bottom to its bore there: 84 % of its volume, minimum 0.40; the pass with planar
# regions, tried again since, finds its caps: 98 %, 0.66), 162 a profile whose composite pass's
# first pair fails (a linking face without a bijective parameterization; refused before session
# 18) and whose first plausible alternative meshes (min 0.80), 6 and 13 a shaft with a cross hole
# and a plate with a boss.
if(TARGET sweep_mesh)
  add_test(NAME cad_family
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/../../benchmark/Sweep_mesher_3/run_nonaffine_family.py
            --family cad --sweep-mesh $<TARGET_FILE:sweep_mesh> --indices 2,3,4,5,6,13,28,36,57,150,162 --jobs 1 --check)
  set_tests_properties(cad_family PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()

# cad_family_composite_choice: cases whose composite pass's first pair is not the part's sweep,
# each held to 0.5 (measured 0.790, 0.658, 0.574, 0.540). 15, an extruded profile whose two
# non-parallel walls rank first, fills the part from wall to wall but poorly (0.361): since
# session 19 such a mesh is compared with the alternatives, and 15 is meshed from its ends. 141,
# a profile whose first pair's hexahedra fill 7 % of it, is meshed from the next alternative by
# the volume check. 201 and 208, nuts whose top's outer edges are rounded, were swept to the top's
# fillet band with the top a linking face (0.061 and 0.164) before the pairs were ranked by the
# planar side faces parallel to a planar cap.
if(TARGET sweep_mesh)
  add_test(NAME cad_family_composite_choice
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/../../benchmark/Sweep_mesher_3/run_nonaffine_family.py
            --family cad --sweep-mesh $<TARGET_FILE:sweep_mesh> --indices 15,141,201,208 --jobs 1 --check
            --min-scaled-jacobian 0.5)
  set_tests_properties(cad_family_composite_choice PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()

# cad_family_poor_layers: blocks with filleted edges whose layers by arc length are poor (below
# 0.2 before the optimization) and whose layers spaced by height lose 0.5 to 1 % more of the
# volume; since session 19 those are kept (measured 0.292, 0.322, 0.381 with -2.0, -1.8, -2.4 %;
# 0.189, 0.135, 0.219 with -1.3, -1.0, -1.4 % before), each held to 0.28 and 3 %.
if(TARGET sweep_mesh)
  add_test(NAME cad_family_poor_layers
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/../../benchmark/Sweep_mesher_3/run_nonaffine_family.py
            --family cad --sweep-mesh $<TARGET_FILE:sweep_mesh> --indices 21,63,112 --jobs 1 --check
            --min-scaled-jacobian 0.28)
  set_tests_properties(cad_family_poor_layers PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()

# cad_family_curved_panels: curved panels (cases from 1000 on: a sector of a thick cylindrical
# shell, 0-2 radial holes, the edges of its outer, inner or both faces rounded), all refused
# before session 20. 1021 and 1036 (outer edges filleted) are found only with cylindrical regions
# separated (recognition pass 3; measured 0.520, 0.542); 1014 (outer edges chamfered, a hole) was
# refused at the planar regions, which took each triangle strip of its plain inner cylinder for a
# plane (0.446 since a planar region needs a vertex inside it); 1037 (inner edges filleted) was
# written with 9 inverted hexahedra swept along its axis, and is swept through its thickness
# (0.295, volume -2.3 %).
if(TARGET sweep_mesh)
  add_test(NAME cad_family_curved_panels
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/../../benchmark/Sweep_mesher_3/run_nonaffine_family.py
            --family cad --sweep-mesh $<TARGET_FILE:sweep_mesh> --indices 1014,1021,1036,1037 --jobs 1 --check)
  set_tests_properties(cad_family_curved_panels PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()
