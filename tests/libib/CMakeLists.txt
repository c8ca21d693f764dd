# ---- forces and statics (ib::forces, ib::statics) ----
add_library(ib_test_quad_net STATIC forces/quad_net.cpp)
target_include_directories(ib_test_quad_net PUBLIC forces)
target_link_libraries(ib_test_quad_net PUBLIC fg::network PRIVATE ib_warnings)
ib_add_test(NAME test_spring_forces SOURCES forces/test_spring_forces.cpp LIBS ib::forces ib_test_quad_net)
ib_add_test(NAME test_tether_forces SOURCES forces/test_tether_forces.cpp LIBS ib::forces ib_test_quad_net)
ib_add_test(NAME test_beam_forces SOURCES forces/test_beam_forces.cpp LIBS ib::forces)
ib_add_test(NAME test_pressure_load SOURCES forces/test_pressure_load.cpp LIBS ib::forces ib_test_quad_net)
ib_add_test(NAME test_force_sum SOURCES forces/test_force_sum.cpp LIBS ib::forces ib_test_quad_net)
ib_add_test(NAME test_contact_penalty SOURCES forces/test_contact_penalty.cpp LIBS ib::forces ib_test_quad_net)
add_library(ib_test_membrane_reference STATIC statics/membrane_reference.cpp)
target_include_directories(ib_test_membrane_reference PUBLIC statics)
target_link_libraries(ib_test_membrane_reference PRIVATE ib_warnings)
ib_add_test(NAME test_membrane_reference SOURCES statics/test_membrane_reference.cpp LIBS ib_test_membrane_reference)
add_library(ib_test_membrane_cases STATIC statics/membrane_cases.cpp statics/membrane_tables.cpp)
target_link_libraries(ib_test_membrane_cases
  PUBLIC ib::statics ib_test_quad_net ib_test_membrane_reference GTest::gtest PRIVATE ib_warnings)
target_include_directories(ib_test_membrane_cases PUBLIC statics)
ib_add_test(NAME test_static_solver SOURCES statics/test_static_solver.cpp
            LIBS ib::statics ib_test_membrane_cases ib_test_membrane_reference)
ib_add_test(NAME test_static_contact SOURCES statics/test_static_contact.cpp
            LIBS ib::statics ib_test_membrane_cases)
ib_add_test(NAME test_static_load_path SOURCES statics/test_static_load_path.cpp
            LIBS ib::statics ib_test_membrane_cases)
ib_add_test(NAME test_linear_solve SOURCES statics/test_linear_solve.cpp LIBS ib::statics)
ib_add_test(NAME test_static_ptc SOURCES statics/test_static_ptc.cpp
            LIBS ib::statics ib_test_membrane_cases)
ib_add_test(NAME test_static_refinement SOURCES statics/test_static_refinement.cpp
            LIBS ib_test_membrane_cases LABELS slow)
# end forces and statics

# ---- scene, output, driver (ib::run; issue 4) ----
ib_add_test(NAME test_scene SOURCES scene/test_scene.cpp LIBS ib::run)
ib_add_test(NAME test_scene_static SOURCES scene/test_scene_static.cpp LIBS ib::run)
ib_add_test(NAME test_checkpoint_io SOURCES output/test_checkpoint_io.cpp LIBS ib::run)
ib_add_test(NAME test_results_folder SOURCES output/test_results_folder.cpp LIBS ib::run)
ib_add_test(NAME test_vti_writer SOURCES output/test_vti_writer.cpp LIBS ib::run VTK::IOXML)
add_library(ib_test_membrane_case STATIC run/membrane_case.cpp)
target_include_directories(ib_test_membrane_case PUBLIC run)
target_link_libraries(ib_test_membrane_case PUBLIC ib::run ib::forces ib_test_quad_net nlohmann_json::nlohmann_json PRIVATE ib_warnings)
target_compile_definitions(ib_test_membrane_case PRIVATE IB_BINARY_DIR="${PROJECT_BINARY_DIR}")
# The whole-pipeline cases: each source builds a default test and, with IB_SLOW_CASES, its
# grid-convergence study (LABELS slow; results in docs/validation.md).
ib_add_test(NAME test_resume SOURCES run/test_resume.cpp LIBS ib::run ib_test_membrane_case)
ib_add_test(NAME test_start_from SOURCES run/test_start_from.cpp LIBS ib::run ib_test_quad_net fmt::fmt)
ib_add_test(NAME test_blowup_guard SOURCES run/test_blowup_guard.cpp LIBS ib::run ib_test_membrane_case)
foreach(_case laplace_sphere ellipsoid_relaxation static_ib stability)
  ib_add_test(NAME test_${_case} SOURCES run/test_${_case}.cpp LIBS ib::run ib_test_membrane_case)
  ib_add_test(NAME test_${_case}_slow SOURCES run/test_${_case}.cpp LIBS ib::run ib_test_membrane_case LABELS slow)
  target_compile_definitions(test_${_case}_slow PRIVATE IB_SLOW_CASES)
endforeach()
# Long runs (issue 8, docs/stability.md "Long runs and perturbed starts"): ten cycles of an
# oscillating membrane and perturbed starts, slow only.
ib_add_test(NAME test_long_runs SOURCES run/test_long_runs.cpp LIBS ib::run ib_test_membrane_case LABELS slow)
# end scene, output, driver

# ---- core numerics (ib::core): grid, kernels, coupling, fluid, integrators ----
ib_add_test(NAME test_grid SOURCES grid/test_grid.cpp LIBS ib::core)
ib_add_test(NAME test_delta_kernels SOURCES kernels/test_delta_kernels.cpp LIBS ib::core fmt::fmt)
ib_add_test(NAME test_spread_interpolate SOURCES coupling/test_spread_interpolate.cpp LIBS ib::core fmt::fmt)
ib_add_test(NAME test_navier_stokes_fft SOURCES fluid/test_navier_stokes_fft.cpp LIBS ib::core fmt::fmt)
ib_add_test(NAME test_taylor_green SOURCES fluid/test_taylor_green.cpp LIBS ib::core fmt::fmt)
ib_add_test(NAME test_ib_integrator SOURCES integrators/test_ib_integrator.cpp LIBS ib::core fmt::fmt)
ib_add_test(NAME test_direct_forcing SOURCES integrators/test_direct_forcing.cpp LIBS ib::core ib::forces fmt::fmt)
ib_add_test(NAME test_stiff_springs SOURCES integrators/test_stiff_springs.cpp LIBS ib::core ib::forces fmt::fmt)

# ---- flow driving and probes (ib::flow; issue 7) ----
ib_add_test(NAME test_flow_forcing SOURCES flow/test_flow_forcing.cpp LIBS ib::flow)
ib_add_test(NAME test_flow_waveform SOURCES flow/test_flow_waveform.cpp LIBS ib::flow)
ib_add_test(NAME test_valve_probes SOURCES flow/test_valve_probes.cpp LIBS ib::flow ib_test_quad_net)
ib_add_test(NAME test_flow_scene SOURCES flow/test_flow_scene.cpp LIBS ib::run)
# end flow
