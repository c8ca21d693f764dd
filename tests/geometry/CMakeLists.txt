# Geometry generators (issue 6): every geometry/*.geo meshes with the gmsh CLI at a coarse
# size into quads only with no degenerate element; the valves' gaps pass the check at their
# example's grid spacing; with fibregen built, fibregen accepts each mesh with the example's
# config without a warning and the network has the designed chords and tethers.
# The checks are a Python script (Debian's numpy, hence /usr/bin/python3, shared/TOOLCHAIN.md).
find_program(IB_GMSH_EXE gmsh)
find_program(IB_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT IB_GMSH_EXE OR NOT IB_SYSTEM_PYTHON)
  message(STATUS "tests/geometry: gmsh or /usr/bin/python3 not found, geometry tests skipped")
  return()
endif()

set(_geometry_cases
  membrane_square membrane_circle sphere ellipsoid tube mitral_housing aortic_housing
  aortic_valve aortic_valve_dynamic aortic_valve_flipped mitral_valve mitral_valve_dynamic mitral_valve_3_1
  mitral_valve_scalloped)
set(_fibregen_arg)
if(TARGET fibregen)
  set(_fibregen_arg --fibregen "$<TARGET_FILE:fibregen>")
endif()
foreach(_case IN LISTS _geometry_cases)
  add_test(NAME geometry.${_case}
           COMMAND "${IB_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_geometry.py" ${_case}
                   --gmsh "${IB_GMSH_EXE}" --work "${CMAKE_CURRENT_BINARY_DIR}/work" ${_fibregen_arg})
  set_tests_properties(geometry.${_case} PROPERTIES LABELS "unit;geometry" TIMEOUT 120)
endforeach()

# Bad input: pleats that do not divide the leaflets' sections are refused with a message that
# names the parameter and the leaflet.
add_test(NAME geometry.mitral_valve_bad_scallops
         COMMAND "${IB_GMSH_EXE}" -2 "${CMAKE_SOURCE_DIR}/geometry/mitral_valve.geo"
                 -setnumber scallop_depth 2 -setnumber scallops 4 -setnumber mesh_size 1.5
                 -format msh41 -o "${CMAKE_CURRENT_BINARY_DIR}/work/bad_scallops.msh")
set_tests_properties(geometry.mitral_valve_bad_scallops PROPERTIES LABELS "unit;geometry" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "2 x scallops \\(8\\) must be a multiple of the anterior leaflet's chords \\+ 1 \\(3\\)")

# The examples' flow waveforms: mean flow = the setting, the shape of Section 3.2.1.
add_test(NAME geometry.flow_waveforms
         COMMAND "${IB_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_waveforms.py")
set_tests_properties(geometry.flow_waveforms PROPERTIES LABELS "unit;geometry" TIMEOUT 60)
