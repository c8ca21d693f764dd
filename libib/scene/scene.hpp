#pragma once
// The scene file of ibsolve (docs/scene-format.md): which networks, in which fluid box, on
// which grid, for how long, with which loads, probes and outputs. Parsed once into these
// plain structs by read_scene(): defaults filled in, ranges checked, strings turned into
// enums, unknown keys rejected, relative paths resolved against the scene file's folder.
// SI units throughout (m, s, kg/m^3, Pa s, Pa).

#include <Eigen/Core>

#include <nlohmann/json_fwd.hpp>

#include "forces/contact_penalty.hpp"  // ContactLaw
#include "forces/network_forces.hpp"  // Hold
#include "forces/pressure_load.hpp"  // RampShape, PressureSide, PressureSplit
#include "kernels/kernel_type.hpp"   // KernelType
#include "flow/flow_spec.hpp"
#include "integrators/ib_integrator.hpp"  // Predictor          // FlowSpec, FlowProbeSpec (issue 7, docs/scene-format.md "## flow")

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ib {

enum class RunMode {
  dynamic,    // fibres in fluid, explicit IB time stepping (Sections 2.1, 2.5)
  statics,    // "static": the structure alone, no fluid (Newton equilibrium, issue 7)
  static_ib,  // "static-ib": the paper's quasi-static IB analysis (fluid at rest, loads ramped, run to rest)
};

enum class ProbeType { pressure, velocity };

enum class InitialVelocity { zero, taylor_green };  // "zero", "taylor-green"

// A rigid placement of a network: X' = R X + translate (rotation about the origin of the
// network's coordinates, then the translation).
struct StructureSpec {
  std::filesystem::path network;  // resolved path of the network file
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();  // [m]
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  // How the rotation was given, echoed as given: "none", "axis-angle" or "euler".
  std::string rotate_kind = "none";
  Eigen::Vector3d rotate_axis = Eigen::Vector3d::UnitZ();  // axis-angle: unit axis
  double rotate_angle_deg = 0.0;                           // axis-angle: angle [deg]
  Eigen::Vector3d euler_deg = Eigen::Vector3d::Zero();     // euler: intrinsic z-y'-x'' [deg]
  // Penalty contact between the network's regions that share no point (forces/contact_penalty.hpp):
  // off when contact_distance is 0. contact_stiffness 0: the median segment stiffness.
  double contact_distance = 0.0;   // [m]
  double contact_stiffness = 0.0;  // [N/m]
  ContactLaw contact_law = ContactLaw::linear;  // contact.law: "linear" or "smooth"
  // Points held in place by direct forcing instead of springs (forces/network_forces.hpp):
  // "none", "tethered" or "all"; modes "dynamic" and "static-ib" only.
  Hold hold = Hold::none;
};

struct FluidSpec {
  double density = 1000.0;     // rho [kg/m^3]
  double viscosity = 1.0e-3;   // mu [Pa s]
  Eigen::Vector3d box = Eigen::Vector3d::Constant(0.04);  // [Lx, Ly, Lz] [m], periodic
  std::array<int, 3> grid = {32, 32, 32};                  // cells per direction
  bool convection = true;  // false: Stokes (the convective term is not computed)
};

struct TimeSpec {
  double dt = 1.0e-5;             // [s]
  // "dt": "auto" (docs/stability.md): dt = dt_safety x the stable estimate of
  // run/stable_dt.hpp, rounded down so that output_every (or end) is a whole multiple.
  bool dt_auto = false;
  double dt_safety = 0.5;
  double dt_estimate = 0.0;  // auto: the stable estimate [s] (computed at parse time)
  std::string dt_set_by;     // auto: the spring that set it and the formula
  double end = 0.01;              // [s]
  double output_every = 0.001;    // [s], a multiple of dt
  std::int64_t checkpoint_every = 0;  // steps between checkpoints; 0: only at the end

  // Derived at parse time (the ratios are checked to be integers).
  std::int64_t num_steps = 0;     // end / dt
  std::int64_t output_stride = 0; // output_every / dt
};

struct ProbeSpec {
  std::string name;  // a CSV column name (for velocity probes: name_u, name_v, name_w)
  ProbeType type = ProbeType::pressure;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // [m], inside the box
};

struct InitialVelocitySpec {
  InitialVelocity type = InitialVelocity::zero;
  // Taylor-Green: u = A sin(kx x) cos(ky y), v = -A (kx/ky) cos(kx x) sin(ky y), w = 0,
  // kx = 2 pi / Lx, ky = 2 pi / Ly (divergence-free on the periodic box).
  double amplitude = 0.0;  // A [m/s]
};

struct SnapshotSpec {
  double every = 0.0;  // [s], a multiple of output_every; 0: no snapshots
  bool velocity = true;
  bool pressure = true;
  std::int64_t stride = 0;  // derived: every / dt (0 when off)
};

struct LoadSpec {
  std::string region;  // region name in the networks
  double value = 0.0;  // final pressure [Pa]
  double ramp = 0.0;   // time to reach `value` [s]; 0 applies it at once
  double start = 0.0;  // p = 0 before this time [s]; the ramp starts here
  RampShape ramp_shape = RampShape::linear;         // "linear" | "smooth": (1 - cos(pi t/T))/2
  PressureSide side = PressureSide::along_normal;   // "along-normal" | "against-normal" (n_E of Eqs. 7-8)
  PressureSplit distribution = PressureSplit::even; // "even" (five points, the paper) | "centre"
};

// Stops the run when the state stops being physical (docs/scene-format.md, "guard").
struct GuardSpec {
  double max_cfl = 1.0;  // stop when max |u| dt / h exceeds this
  // Stop when the total (kinetic + elastic) energy grows by more than `energy_growth` over
  // `window` steps (checked from step 4 window on, so that a load ramp's polynomial growth
  // from zero is not mistaken for an instability) ...
  double energy_growth = 100.0;
  std::int64_t window = 10;
  // ... or, in a scene without loads (no external power, so the energy can only decay),
  // when it exceeds `energy_bound` times its initial value.
  double energy_bound = 10.0;
};

// Options of the structure-only static solver (mode "static", ib::statics). The loads'
// ramps define the load path: the equilibrium is sought at the longest ramp time, where
// every load has its final value, in load steps along it.
// The load steps: `load_steps` N gives N equal steps of 1/N (halved where Newton fails);
// otherwise adaptive from `first_step`, doubled after easy steps up to `max_step`.
struct StaticSpec {
  double tolerance = 1.0e-9;    // ||F|| <= tolerance x max(largest ||F_m||, s_max x mean rest length)
  int max_iterations = 60;      // Newton iterations per load step
  int load_steps = 0;           // N equal load steps; 0: adaptive (first_step, max_step)
  double first_step = 0.1;      // first load step, a fraction of the full load
  double max_step = 0.5;        // largest load step, a fraction of the full load
  bool dynamic_relaxation = true;  // fall back to dynamic relaxation where Newton fails
  // "newton" (load-stepped Newton) or "ptc" (pseudo-transient continuation at the full
  // load, statics/static_solver.hpp); ptc_iterations: its pseudo-time steps.
  enum class Method { newton, ptc } method = Method::newton;
  int ptc_iterations = 5000;
  bool tension_only = false;  // springs carry no compression (forces/spring_forces.hpp)
  // "unloaded" (the given positions are first brought to equilibrium at zero load) or
  // "loaded" (method "ptc" only: the full load at once from the given positions, for a start
  // that is already deformed, e.g. an earlier equilibrium from ibpost --export-network).
  bool loaded_start = false;
  // A results folder of an earlier run (of these structures, meshed alike or not): its last
  // frame's displacements carried over to these points are the start (run/start_from.hpp);
  // implies a loaded start. Empty: none.
  std::filesystem::path start_from;
};

// Stopping rule of the quasi-static IB analysis (mode "static-ib", Section 2.5.1 of the
// paper: the valve in fluid at rest, the pressure applied slowly, run until it settles).
// Checked at every output time once every load has reached its final value (the longest
// ramp); `time.end` is the time limit: a run that has not settled by then fails.
struct StaticIbSpec {
  double velocity_tolerance = 1.0e-5;      // max |u| over the grid nodes [m/s]
  double displacement_tolerance = 1.0e-7;  // max |X(t) - X(t - output_every)| over the points [m]
};

struct Scene {
  std::filesystem::path file;  // the scene file (for messages)
  std::string description;     // free text, echoed
  RunMode mode = RunMode::dynamic;
  std::vector<StructureSpec> structures;
  FluidSpec fluid;
  TimeSpec time;
  KernelType kernel = KernelType::ib4;
  std::vector<ProbeSpec> probes;
  InitialVelocitySpec initial_velocity;
  SnapshotSpec snapshots;
  std::vector<LoadSpec> loads;
  GuardSpec guard;
  StaticSpec statics;
  StaticIbSpec static_ib;
  std::optional<FlowSpec> flow;           // the flow block (scene/flow_scene.hpp)
  std::vector<FlowProbeSpec> flow_probes;  // probes of type pressure_drop, flow_rate, orifice_area, displacement
  // Where a step's forces are evaluated (IbParams::predictor): "previous_weights" (the
  // current velocity at the last step's weights, the default), "interpolate" (Peskin's
  // midpoint rule: one interpolation per step more) or "extrapolate" (from the last step's
  // velocity: one weight set and one interpolation fewer, but a 0.29x stable dt).
  Predictor predictor = Predictor::previous_weights;
  int hold_iterations = 2;  // direct-forcing corrections per step (IbParams::direct_forcing_iterations)
  // "semi_implicit": {"stiffer_than": s, "theta": 1}: the segments and tethers of stiffness
  // >= s [N/m] are evaluated semi-implicitly (integrators/stiff_springs.hpp) and set no
  // time-step limit; 0: off (every spring explicit). Modes "dynamic" and "static-ib".
  double semi_implicit_stiffer_than = 0.0;
  double semi_implicit_theta = 1.0;
  StiffModel semi_implicit_model = StiffModel::row_sum;  // "model": "row_sum" or "overlap"

  bool needs_fluid() const { return mode != RunMode::statics; }
};

// Reads and validates a scene file. Throws fg::InputError naming the file and the key path,
// e.g. "sphere.json: fluid.grid[1]: expected an integer in [4, 4096], got -3".
Scene read_scene(const std::filesystem::path& file);

// The same from parsed JSON; relative paths resolve against `file`'s folder.
Scene parse_scene(const nlohmann::json& j, const std::filesystem::path& file);

// The resolved scene, every default filled in (echoed into run.json). parse_scene of it
// gives back the same Scene.
nlohmann::json scene_to_json(const Scene& scene);

const char* to_string(RunMode m);
const char* kernel_name(KernelType k);
const char* to_string(ProbeType t);
const char* to_string(InitialVelocity v);
const char* to_string(RampShape r);
const char* to_string(PressureSide s);
const char* to_string(PressureSplit d);
const char* to_string(Hold h);

}  // namespace ib
