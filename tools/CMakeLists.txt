# One executable per tool.

# ---- ibpost (issue 5); ibplot.py is copied next to it, where ibpost looks first ----------
add_executable(ibpost ibpost.cpp)
target_link_libraries(ibpost PRIVATE fg::post CLI11::CLI11 spdlog::spdlog fmt::fmt ib_version ib_warnings)
target_compile_definitions(ibpost PRIVATE IB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/ibplot.py"
  COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/ibplot.py" "${CMAKE_CURRENT_BINARY_DIR}/ibplot.py"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ibplot.py")
add_custom_target(ibplot_script DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/ibplot.py")
add_dependencies(ibpost ibplot_script)
# end ibpost (issue 5)

# ---- ibsolve (issue 4) --------------------------------------------------------------------
add_executable(ibsolve ibsolve.cpp)
target_link_libraries(ibsolve PRIVATE ib::run CLI11::CLI11 spdlog::spdlog fmt::fmt ib_version ib_warnings)
# end ibsolve (issue 4)

# ---- fibregen (issue 3) -------------------------------------------------------------------
add_executable(fibregen fibregen.cpp)
target_link_libraries(fibregen PRIVATE fg::fibregen CLI11::CLI11 spdlog::spdlog fmt::fmt ib_version ib_warnings)
# end fibregen (issue 3)
