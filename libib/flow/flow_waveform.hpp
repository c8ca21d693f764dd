#pragma once
// A flow waveform F(t): the volume flow rate through the tube over one cardiac cycle
// (Section 2.5.2), read from a CSV of samples and interpolated linearly, repeated
// periodically. The file holds "time,flow" rows (an optional header line first); times in
// seconds, strictly increasing; flows in the unit given by the caller (the examples use
// L/min), converted to m^3/s on reading.

#include <filesystem>
#include <vector>

namespace ib {

enum class FlowUnit { litre_per_minute, millilitre_per_second, cubic_metre_per_second };

// Factor from `unit` to m^3/s (1 L/min = 1e-3 / 60 m^3/s).
double to_cubic_metres_per_second(FlowUnit unit);

struct FlowWaveform {
  std::vector<double> time;  // sample times [s], strictly increasing, >= 2 samples
  std::vector<double> flow;  // F at those times [m^3/s]
  // Periodic: F(t + P) = F(t) with P = time.back() - time.front(), the last sample being the
  // start of the next cycle. Otherwise F is held constant outside [time.front(), time.back()].
  bool periodic = true;

  double period() const { return time.back() - time.front(); }
  double at(double t) const;  // F(t) [m^3/s], linear interpolation
};

// Reads a waveform file. Throws fg::InputError naming the file and line for a missing file,
// a row that is not two numbers, fewer than two samples or times that do not increase.
FlowWaveform read_flow_waveform(const std::filesystem::path& file, FlowUnit unit, bool periodic);

}  // namespace ib
