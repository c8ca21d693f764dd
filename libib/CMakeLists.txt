# libib: the IB solver, one target per module group, each owned by one piece of work.
# Order follows the dependencies: core numerics <- forces <- statics <- run (scene, output, driver).

# ---- ib::core: grid, FFT fluid solver, delta kernels, spreading/interpolation, integrators ----
add_library(ib_core
  grid/grid.cpp
  grid/thread_pool.cpp
  grid/field_ops.cpp
  kernels/kernel_type.cpp
  coupling/delta_weights.cpp
  coupling/spread_interpolate.cpp
  fluid/periodic_fft.cpp
  fluid/navier_stokes_fft.cpp
  fluid/taylor_green.cpp
  integrators/ib_integrator.cpp
  integrators/stiff_springs.cpp
)
add_library(ib::core ALIAS ib_core)
target_include_directories(ib_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ib_core
  PUBLIC fg::network Eigen3::Eigen Threads::Threads
  PRIVATE FFTW::Threads fmt::fmt spdlog::spdlog ib_warnings)

# ---- ib::forces: springs, tethers, beams, pressure loads (ForceModel implementations) ----
add_library(ib_forces
  forces/spring_forces.cpp
  forces/tether_forces.cpp
  forces/beam_forces.cpp
  forces/pressure_load.cpp
  forces/force_sum.cpp
  forces/point_hash.cpp
  forces/contact_penalty.cpp
  forces/network_forces.cpp
)
add_library(ib::forces ALIAS ib_forces)
target_include_directories(ib_forces PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ib_forces PUBLIC fg::network Eigen3::Eigen fmt::fmt PRIVATE ib_warnings)

# ---- ib::statics: structure-only static equilibrium (Newton, load stepping, contact) ----
add_library(ib_statics
  statics/linear_solve.cpp
  statics/dynamic_relaxation.cpp
  statics/static_solver.cpp
)
add_library(ib::statics ALIAS ib_statics)
target_include_directories(ib_statics PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ib_statics PUBLIC ib::forces Eigen3::Eigen PRIVATE UMFPACK::UMFPACK fmt::fmt ib_warnings)

# ---- ib::flow: flow driving in a tube (waveform, forcing zone, wall) and its probes (issue 7) ----
add_library(ib_flow
  flow/flow_waveform.cpp
  flow/tube_section.cpp
  flow/flow_forcing.cpp
  probes/section_probes.cpp
  probes/orifice_area.cpp
  probes/valve_events.cpp
  probes/flow_probes.cpp
)
add_library(ib::flow ALIAS ib_flow)
target_include_directories(ib_flow PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ib_flow PUBLIC ib::core fg::network Eigen3::Eigen PRIVATE fmt::fmt ib_warnings)

# ---- ib::run: scene file, output (frames, probes, snapshots, checkpoints), the driver ----
add_library(ib_run
  scene/json_reader.cpp
  scene/scene.cpp
  scene/flow_scene.cpp
  output/checkpoint_io.cpp
  output/results_folder.cpp
  output/progress_line.cpp
  output/vti_writer.cpp
  run/blowup_guard.cpp
  run/run_json.cpp
  run/run_simulation.cpp
  run/run_static.cpp
  run/scene_setup.cpp
  run/stable_dt.cpp
  run/start_from.cpp
  run/state_checkpoint.cpp
)
add_library(ib::run ALIAS ib_run)
target_include_directories(ib_run PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ib_run
  PUBLIC ib::core ib::forces ib::statics ib::flow fg::network Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt spdlog::spdlog ib_version VTK::IOXML VTK::CommonCore VTK::CommonDataModel ib_warnings)
