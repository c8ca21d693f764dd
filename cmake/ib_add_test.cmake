# ib_add_test(NAME name SOURCES a.cpp ... LIBS target ... [LABELS label ...] [TIMEOUT s])
# One GoogleTest executable per tested header, its test cases registered with ctest.
# Tests labelled "slow" are validation runs kept out of CI (ctest -LE slow).
function(ib_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main ib_warnings)
  target_compile_definitions(${T_NAME} PRIVATE
    IB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" IB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set(_labels ${T_LABELS})
  if(NOT _labels)
    set(_labels unit)
  endif()
  gtest_discover_tests(${T_NAME}
    DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    PROPERTIES LABELS "${_labels}" TIMEOUT ${T_TIMEOUT})
endfunction()
