# fg::network — the file formats shared by the three tools (network, frames) and the
# element math (Eqs. 7-8, Appendix A). Needs only Eigen, nlohmann-json and fmt, so libib
# can link it without gmsh, assimp or CGAL.
add_library(fg_network
  network/frame_io.cpp
  element/quad_reconstruction.cpp
)
add_library(fg::network ALIAS fg_network)
target_include_directories(fg_network PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fg_network
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE ib_warnings)
