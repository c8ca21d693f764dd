#include "flow/flow_waveform.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>
#include <string_view>

namespace ib {
namespace {

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// The whole of `s` as a finite number, or false.
bool parse_number(std::string_view s, double& v) {
  s = trim(s);
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(v);
}

}  // namespace

double to_cubic_metres_per_second(FlowUnit unit) {
  switch (unit) {
    case FlowUnit::litre_per_minute: return 1.0e-3 / 60.0;
    case FlowUnit::millilitre_per_second: return 1.0e-6;
    case FlowUnit::cubic_metre_per_second: return 1.0;
  }
  return 1.0;
}

double FlowWaveform::at(double t) const {
  const double t0 = time.front(), t1 = time.back();
  if (periodic) {
    const double P = t1 - t0;
    t = t0 + (t - t0) - P * std::floor((t - t0) / P);  // into [t0, t1)
  }
  if (t <= t0) return flow.front();
  if (t >= t1) return flow.back();
  const auto k = std::size_t(std::upper_bound(time.begin(), time.end(), t) - time.begin()) - 1;
  const double w = (t - time[k]) / (time[k + 1] - time[k]);
  return (1.0 - w) * flow[k] + w * flow[k + 1];
}

FlowWaveform read_flow_waveform(const std::filesystem::path& file, FlowUnit unit, bool periodic) {
  std::ifstream in(file);
  if (!in) throw fg::InputError(fmt::format("{}: cannot open flow waveform file", file.string()));
  const double scale = to_cubic_metres_per_second(unit);
  FlowWaveform w;
  w.periodic = periodic;
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    const auto s = trim(line);
    if (s.empty() || s.front() == '#') continue;
    const auto comma = s.find(',');
    double t = 0.0, q = 0.0;
    const bool ok = comma != std::string_view::npos && s.find(',', comma + 1) == std::string_view::npos &&
                    parse_number(s.substr(0, comma), t) && parse_number(s.substr(comma + 1), q);
    if (!ok) {
      double first = 0.0;  // a header line such as "time_s,flow_l_per_min": text, not a number
      if (no == 1 && !parse_number(s.substr(0, comma), first)) continue;
      throw fg::InputError(fmt::format("{}: line {}: expected \"time,flow\" (two numbers), got \"{}\"",
                                       file.string(), no, s));
    }
    if (!w.time.empty() && !(t > w.time.back()))
      throw fg::InputError(fmt::format("{}: line {}: time {} s does not increase (previous {} s)",
                                       file.string(), no, t, w.time.back()));
    w.time.push_back(t);
    w.flow.push_back(q * scale);
  }
  if (w.time.size() < 2)
    throw fg::InputError(fmt::format("{}: expected at least two \"time,flow\" samples, got {}",
                                     file.string(), w.time.size()));
  return w;
}

}  // namespace ib
