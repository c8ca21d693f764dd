# fg::network — the file formats shared by the three tools (network, frames) and the
# element math (Eqs. 7-8, Appendix A). Needs only Eigen, nlohmann-json and fmt, so libib
# can link it without gmsh, assimp or CGAL.
add_library(fg_network
  network/atomic_file.cpp
  network/frame_io.cpp
  network/run_structures.cpp
  network/network_io.cpp
  network/network_reader.cpp
  network/network_schema.cpp
  network/network_validate.cpp
  network/network_writer.cpp
  element/quad_reconstruction.cpp
  element/surface_strain.cpp
  element/fibre_measures.cpp
)
add_library(fg::network ALIAS fg_network)
target_include_directories(fg_network PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fg_network
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE ib_warnings)

# ---- fibregen (issue 3): mesh import, network construction, checks, export ----------------
# gmsh and assimp stay inside fg_mesh's importer TUs, CGAL inside fg_gap_check's one TU and
# VTK inside fg_fibregen's exporter: all PRIVATE, so nothing linking fg::network sees them.
add_library(fg_mesh
  mesh/read_mesh.cpp
  mesh/gmsh_import.cpp
  mesh/assimp_import.cpp
  mesh/triangle_split.cpp
  mesh/msh_reader.cpp
)
target_include_directories(fg_mesh PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fg_mesh
  PUBLIC Eigen3::Eigen fg_network
  PRIVATE Gmsh::Gmsh assimp::assimp fmt::fmt ib_warnings)
add_library(fg_gap_check checks/gap_check.cpp)  # CGAL (and its -frounding-math) only here
target_include_directories(fg_gap_check PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fg_gap_check PUBLIC fg_network PRIVATE CGAL::CGAL ib_warnings)
add_library(fg_fibregen
  construct/fibregen_config.cpp
  construct/build_network.cpp
  construct/beam_network.cpp
  construct/chord_network.cpp
  construct/tether_network.cpp
  construct/segment_owner.cpp
  construct/sha256.cpp
  checks/mesh_checks.cpp
  checks/network_summary.cpp
  export/ibamr_export.cpp
  export/vtk_export.cpp
)
add_library(fg::fibregen ALIAS fg_fibregen)
target_include_directories(fg_fibregen PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fg_fibregen
  PUBLIC fg_network fg_mesh fg_gap_check Eigen3::Eigen
  PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel nlohmann_json::nlohmann_json fmt::fmt ib_version ib_warnings)
# end fibregen (issue 3)

# ---- ibpost (issue 5): post-processing; VTK only inside post/vtk_output.cpp (PRIVATE) ------
add_library(fg_post
  post/post_model.cpp
  post/element_fields.cpp
  post/fold_angle.cpp
  post/frame_summary.cpp
  post/probe_series.cpp
  post/elements_csv.cpp
  post/summary_json.cpp
  post/pvd_series.cpp
  post/plot_data.cpp
  post/staged_output.cpp
  post/vtk_output.cpp
  post/run_post.cpp
)
add_library(fg::post ALIAS fg_post)
target_include_directories(fg_post PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fg_post
  PUBLIC fg::network
  PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel spdlog::spdlog fmt::fmt
          nlohmann_json::nlohmann_json ib_warnings)
# end ibpost (issue 5)
