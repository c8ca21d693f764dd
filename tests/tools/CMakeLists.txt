# Tool tests run the built executables (paths passed as compile definitions).
# ibpost (issue 5)
ib_add_test(NAME test_ibpost_cli SOURCES test_ibpost_cli.cpp LIBS fg::network VTK::IOXML nlohmann_json::nlohmann_json)
target_compile_definitions(test_ibpost_cli PRIVATE IBPOST_EXE="$<TARGET_FILE:ibpost>")
add_dependencies(test_ibpost_cli ibpost)
