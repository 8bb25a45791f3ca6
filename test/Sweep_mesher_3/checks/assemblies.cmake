# assemblies: the bundled assemblies (examples/Sweep_mesher_3/data/assemblies, made by
# make_assemblies.py with OCC's fragment) through sweep_mesh's assembly mode, read back by VTK
# and meshio: one conformal mesh (faces shared by at most two hexahedra, the faces between parts
# as the report counts them, no duplicate nodes, boundary on the exterior, interfaces on the
# shared triangles), one BlockId and one MSH physical volume per part, no inverted hexahedron,
# min scaled Jacobian >= 0.3, volume within 1 %; the assemblies that must be refused (curved
# contacts not imprinted, discs that overlap across
# a crank arm, overlaps) exit 1 with their
# reason and write nothing. The "_not_imprinted" ones are the same parts triangulated one by
# one, which sweep_mesh imprints where they touch over planes.
if(TARGET sweep_mesh)
  add_test(NAME assemblies
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh>)
  set_tests_properties(assemblies PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()

# assembly_family: the first 40 of the randomized family of assemblies (make_assemblies.py
# --family: stacks of coaxial cylinders, plates with up to four pins, tubes in segments, gears of
# 6 to 16 teeth, rows of boxes, random dimensions from fixed seeds), with the same checks.
if(TARGET sweep_mesh)
  add_test(NAME assembly_family
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --family 40)
  set_tests_properties(assembly_family PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()

# assembly_family_not_imprinted: the same 40, each part triangulated on its own at a size of its
# own (make_assemblies.py --family 40 --not-imprinted): imprinted where they touch over planes,
# then checked the same way; the gears, whose teeth touch the hub's curved wall, are refused.
if(TARGET sweep_mesh)
  add_test(NAME assembly_family_not_imprinted
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --family 40 --not-imprinted)
  set_tests_properties(assembly_family_not_imprinted PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()

# assembly_family_cranks: 12 random cranks (make_assemblies.py --family 12 --kinds crank: one or
# two throws, box or stadium arms, pins at random angles and offsets), each arm taking a journal's
# mesh on its source cap and a pin's inside its target cap; imprinted, then triangulated one by
# one, with the same checks.
if(TARGET sweep_mesh)
  add_test(NAME assembly_family_cranks
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --family 12 --kinds crank)
  add_test(NAME assembly_family_cranks_not_imprinted
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --family 12 --kinds crank --not-imprinted)
  set_tests_properties(assembly_family_cranks assembly_family_cranks_not_imprinted PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()

# assembly_family_beams: 12 random beams on 2 to 4 pillars (make_assemblies.py --family 12 --kinds
# beam: pillars as deep as the beam, flush with one of its faces, or inset; the end ones flush
# with the beam's ends or not), so that the pillars' tops reach part of the beam's cap border;
# imprinted, then triangulated one by one, with the same checks.
if(TARGET sweep_mesh)
  add_test(NAME assembly_family_beams
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --family 12 --kinds beam)
  add_test(NAME assembly_family_beams_not_imprinted
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --family 12 --kinds beam --not-imprinted)
  set_tests_properties(assembly_family_beams assembly_family_beams_not_imprinted PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()

# assembly_family_rings: 24 random closed rings (make_assemblies.py --family 24 --kinds frame,ring:
# mitred frames of 3 to 8 bars round a jittered ellipse, rings cut into 3 to 10 sectors of random
# angles) and 12 tori cut into 3 to 8 sectors (--kinds torus: round caps, annular bands), where the
# last part meets meshed parts on both caps and takes both meshes whole; imprinted, then the
# frames triangulated one by one (12), with the same checks.
if(TARGET sweep_mesh)
  add_test(NAME assembly_family_rings
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --family 24 --kinds frame,ring)
  add_test(NAME assembly_family_tori
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --family 12 --kinds torus)
  add_test(NAME assembly_family_frames_not_imprinted
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --family 12 --kinds frame --not-imprinted)
  set_tests_properties(assembly_family_rings assembly_family_tori assembly_family_frames_not_imprinted PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()

# assembly_family_arrays: 24 random arrays of 1 to 4 x 1 to 4 x 1 to 4 boxes between grid lines of
# random spacing (make_assemblies.py --family 24 --kinds array, at least four boxes round a corner
# in two directions), where a box meets meshed boxes on up to three faces round a corner: the
# first its source cap, the others linking sides taken as the neighbours meshed them; imprinted,
# then triangulated one by one, with the same checks.
if(TARGET sweep_mesh)
  add_test(NAME assembly_family_arrays
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --family 24 --kinds array)
  add_test(NAME assembly_family_arrays_not_imprinted
    COMMAND ${SWEEP_MESHER_3_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/checks/assemblies.py --sweep-mesh $<TARGET_FILE:sweep_mesh> --family 24 --kinds array --not-imprinted)
  set_tests_properties(assembly_family_arrays assembly_family_arrays_not_imprinted PROPERTIES DEPENDS compilation_of__sweep_mesh LABELS "${PROJECT_NAME}")
endif()
