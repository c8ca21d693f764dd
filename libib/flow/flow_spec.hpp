#pragma once
// The flow driving of a dynamic valve-in-a-tube scene (Section 2.5.2) and its probes, as
// plain data. Parsed from the scene's "flow" block and flow probe entries by
// scene/flow_scene.hpp (docs/scene-format.md, "## flow").

#include "flow/flow_waveform.hpp"
#include "flow/tube_section.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ib {

// How the tube wall holds the fluid.
enum class WallTreatment {
  penalty,   // Eulerian penalisation of the nodes outside the tube: no Lagrangian points
  tethered,  // the paper's way: the tube is a tethered fibre network among the structures
};

struct FlowSpec {
  TubeSection tube;
  std::filesystem::path waveform_file;  // resolved path
  FlowUnit unit = FlowUnit::litre_per_minute;
  FlowWaveform waveform;                // read at parse time (errors name the file and line)
  // Forcing zone: a slab of the tube, centred at `zone_centre` along the axis (periodic),
  // `zone_length` long; 0 means four grid cells.
  double zone_centre = 0.0;  // [m]
  double zone_length = 0.0;  // [m]
  WallTreatment wall = WallTreatment::penalty;
  // kappa dt / rho of the penalty/feedback force f = kappa (u_target - u): the fraction of
  // the velocity error removed per step. Explicit in u^n, stable for values in (0, 2); 1
  // removes the whole error in one step (a split step with exact damping).
  double penalty = 1.0;
  // Integral control of the penalised nodes (flow/flow_forcing.hpp): the zone and the wall also
  // carry the pressure gradient that a valve downstream sets up, so that the tube carries F(t)
  // and not F(t) less a slip proportional to dt times that gradient.
  bool integral_control = true;
  // A back-pressure phase (the rig's systolic pressure across the closed valve, Section
  // 3.2.1): from `start` on, the zone stops imposing the flow and pushes against it with a
  // uniform axial force of -p(t) / L_zone, a pump of head p(t) (ramped smoothly over `ramp`),
  // so the fluid can flow back until the valve closes, and the closed valve then carries p.
  // `periodic`: the phase repeats in every period of the (periodic) waveform, from `start`
  // within the cycle to the cycle's end (ramped down over the last `ramp` of the cycle, as up
  // after `start`), where the zone takes up the flow again (several
  // cycles with a closing valve, issue 8); `start` must then lie within the first period.
  struct BackPressure {
    bool active = false;
    double start = 0.0;  // [s]
    double value = 0.0;  // p [Pa]
    double ramp = 0.0;   // [s]
    bool periodic = false;
  } back_pressure;
};

enum class FlowProbeType {
  pressure_drop,  // mean pressure over the upstream minus the downstream tube section
  flow_rate,      // integral of u_axial over the tube section r < R
  orifice_area,   // open area of the tube section not covered by the projected valve quads
  displacement,   // X - X0 of one fibre point
};

struct FlowProbeSpec {
  std::string name;
  FlowProbeType type = FlowProbeType::flow_rate;
  double upstream = 0.0, downstream = 0.0;  // pressure_drop: axial positions [m]
  double at = 0.0;                          // flow_rate: axial position [m]
  std::vector<std::string> regions;         // orifice_area: the valve's regions
  int resolution = 400;                     // orifice_area: raster cells across the diameter
  std::int64_t structure = 0, point = 0;    // displacement: structure index, point in it
};

// The CSV columns of the probes, in order: pressure_drop: name [Pa], name_mmHg;
// flow_rate: name [m^3/s]; orifice_area: name [m^2]; displacement: name_dx, _dy, _dz [m].
std::vector<std::string> flow_probe_columns(const std::vector<FlowProbeSpec>& probes);

}  // namespace ib
