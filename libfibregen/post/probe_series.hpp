#pragma once
// The probe time series of an ibsolve run (RESULTS/probes.csv: header "time,<names>", one row
// per output time, SI units) and the valve events ibpost derives from it.
//
// Columns ibpost interprets (names configurable, defaults below; docs/ibpost.md):
//   dp_valve      [Pa]     pressure difference across the valve, upstream minus downstream
//   flow          [m^3/s]  volume flow rate through the valve
//   orifice_area  [m^2]    the valve's open (orifice) area
// A missing column is not an error: the quantities that need it are reported as absent.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fg {

struct ProbeSeries {
  std::vector<std::string> names;            // column names after "time"
  std::vector<double> time;                  // [s]
  std::vector<std::vector<double>> columns;  // columns[c][row]

  // Index of a column by name, or -1.
  int find(const std::string& name) const;
};

// Throws InputError naming the file and line for a bad header, a row of the wrong width, a
// value that is not a number or times that decrease.
ProbeSeries read_probes(const std::filesystem::path& file);

struct ProbeColumns {
  std::string pressure_difference = "dp_valve";
  std::string flow = "flow";
  std::string orifice_area = "orifice_area";
  // open when the orifice area exceeds min + open_fraction (max - min) of its series (measured
  // from the minimum: the probe's area includes the section outside the closed leaflets)
  double open_fraction = 0.1;
};

struct TimedValue {
  double value = 0.0;
  double time = 0.0;
};

struct ValveEvents {
  std::optional<TimedValue> peak_pressure_difference;  // largest |dp_valve| (value signed)
  std::optional<TimedValue> peak_flow;                 // largest |flow| (value signed)
  std::optional<TimedValue> max_orifice_area;
  double open_threshold = 0.0;          // [m^2], min + open_fraction (max - min) of the area
  std::vector<double> opening_times;    // upward crossings of the threshold [s]
  std::vector<double> closing_times;    // downward crossings [s]
  std::vector<std::string> notes;       // why something is absent
};

ValveEvents valve_events(const ProbeSeries& probes, const ProbeColumns& columns);

}  // namespace fg
