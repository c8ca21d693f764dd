#pragma once
// The flow probes of a run (flow/flow_spec.hpp), evaluated at each output time into
// probes.csv columns (flow_probe_columns), and the orifice-area series kept for the
// opening and closing times at the end of the run.

#include "flow/flow_spec.hpp"
#include "grid/field.hpp"
#include "grid/grid.hpp"
#include "probes/orifice_area.hpp"
#include "probes/section_probes.hpp"
#include "probes/valve_events.hpp"

#include "network/network.hpp"

#include <Eigen/Core>

#include <vector>

namespace ib {

// A network placed in the scene: its first point's index in the scene's point array.
struct PlacedNetwork {
  const fg::Network* net = nullptr;
  std::int64_t offset = 0;
};

class FlowProbes {
 public:
  // X0: the initial positions of all points (displacements are measured from them).
  // Throws fg::InputError for a displacement point or region that does not exist
  // (the scene parser has checked the indices against the structure count already).
  FlowProbes(const Grid& grid, const FlowSpec& flow, std::vector<FlowProbeSpec> probes,
             const std::vector<PlacedNetwork>& networks, Eigen::Matrix3Xd X0);

  bool needs_pressure() const;
  // Appends the values of flow_probe_columns(probes) to row; p may be null when
  // !needs_pressure().
  void append(double t, const ScalarField* p, const VectorField& u, const Eigen::Matrix3Xd& X,
              std::vector<double>& row);
  // On --resume, before the first append: takes the orifice-area series back from the rows an
  // earlier run wrote (ResultsFolder::kept_probe_rows: [time, values...] in the order of
  // `columns`, the results folder's probe columns), so that valve_times() covers the whole
  // run. Rows without this object's columns leave the series empty.
  void restore_series(const std::vector<std::string>& columns, const std::vector<std::vector<double>>& rows);
  // Opening and closing times of each orifice_area probe's series so far.
  std::vector<std::pair<std::string, ValveTimes>> valve_times() const;

 private:
  struct Probe {
    FlowProbeSpec spec;
    std::vector<ValveQuad> quads;  // orifice_area
    std::int64_t point = 0;        // displacement: global index
    std::vector<double> series;    // orifice_area values, for valve_times
  };
  TubeSection tube_;
  SectionProbe section_;
  Eigen::Matrix3Xd X0_;
  std::vector<Probe> probes_;
  std::vector<double> times_;
};

}  // namespace ib
