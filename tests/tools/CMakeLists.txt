# Tool tests run the built executables (paths passed as compile definitions).
# ibpost (issue 5)
ib_add_test(NAME test_ibpost_cli SOURCES test_ibpost_cli.cpp LIBS fg::network VTK::IOXML nlohmann_json::nlohmann_json)
target_compile_definitions(test_ibpost_cli PRIVATE IBPOST_EXE="$<TARGET_FILE:ibpost>")
add_dependencies(test_ibpost_cli ibpost)
# fibregen (issue 3)
ib_add_test(NAME test_fibregen_cli SOURCES test_fibregen_cli.cpp LIBS fg::network)
target_compile_definitions(test_fibregen_cli PRIVATE FIBREGEN_EXE="$<TARGET_FILE:fibregen>")
add_dependencies(test_fibregen_cli fibregen)
# end fibregen (issue 3)
# ibsolve (issue 4)
ib_add_test(NAME test_ibsolve_cli SOURCES test_ibsolve_cli.cpp LIBS ib_test_membrane_case fg::network nlohmann_json::nlohmann_json)
target_compile_definitions(test_ibsolve_cli PRIVATE IBSOLVE_EXE="$<TARGET_FILE:ibsolve>")
add_dependencies(test_ibsolve_cli ibsolve)
ib_add_test(NAME test_ibsolve_cli_slow SOURCES test_ibsolve_cli.cpp LIBS ib_test_membrane_case fg::network nlohmann_json::nlohmann_json LABELS slow)
target_compile_definitions(test_ibsolve_cli_slow PRIVATE IBSOLVE_EXE="$<TARGET_FILE:ibsolve>" IB_SLOW_CASES)
add_dependencies(test_ibsolve_cli_slow ibsolve)
# end ibsolve (issue 4)
# ibsolve on randomly mutated scenes, fibregen on mutated configs, ibpost on damaged results (tests/tools/scene_fuzz.py,
# ~6 s): no crash, no hang, a
# message on stderr, no half-written results.
find_program(IB_FUZZ_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(IB_FUZZ_GMSH gmsh)
if(IB_FUZZ_PYTHON AND IB_FUZZ_GMSH)
  add_test(NAME tools.scene_fuzz
           COMMAND "${IB_FUZZ_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/scene_fuzz.py" --tools "$<TARGET_FILE_DIR:ibsolve>"
                   --work "${CMAKE_CURRENT_BINARY_DIR}/scene_fuzz" --runs 200 --config-runs 100 --post-runs 60 --seed 3)
  set_tests_properties(tools.scene_fuzz PROPERTIES LABELS unit TIMEOUT 300)
endif()
