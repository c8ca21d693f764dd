ib_add_test(NAME test_quad_reconstruction SOURCES element/test_quad_reconstruction.cpp LIBS fg::network)
