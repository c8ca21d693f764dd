# Tests mirror the source tree: tests/libfibregen/<module>/, tests/libib/<module>/, tests/tools/.
add_subdirectory(libfibregen)
add_subdirectory(libib)
add_subdirectory(tools)
add_subdirectory(geometry)
