#include "post/probe_series.hpp"

#include "network/input_error.hpp"
#include "post/valve_crossings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>
#include <utility>

namespace fg {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    auto field = line.substr(start, comma == std::string_view::npos ? line.npos : comma - start);
    while (!field.empty() && (field.front() == ' ' || field.front() == '\t')) field.remove_prefix(1);
    while (!field.empty() && (field.back() == ' ' || field.back() == '\t' || field.back() == '\r'))
      field.remove_suffix(1);
    out.push_back(field);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::optional<TimedValue> peak_abs(const ProbeSeries& p, int c) {
  if (c < 0 || p.time.empty()) return std::nullopt;
  TimedValue best{p.columns[c][0], p.time[0]};
  for (std::size_t i = 1; i < p.time.size(); ++i)
    if (std::abs(p.columns[c][i]) > std::abs(best.value)) best = {p.columns[c][i], p.time[i]};
  return best;
}

}  // namespace

int ProbeSeries::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

ProbeSeries read_probes(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot open probe file", file.string()));
  std::string line;
  if (!std::getline(in, line))
    throw InputError(fmt::format("{}: empty probe file (header \"time,<names>\" expected)",
                                 file.string()));
  std::vector<std::string> header;  // copied: `line` is reused below
  for (auto f : split(line)) header.emplace_back(f);
  if (header.empty() || header[0] != "time")
    throw InputError(fmt::format("{}: line 1: first column must be \"time\", got \"{}\"",
                                 file.string(), header.empty() ? "" : header[0]));
  ProbeSeries p;
  p.names.assign(header.begin() + 1, header.end());
  p.columns.resize(p.names.size());

  for (std::size_t lineno = 2; std::getline(in, line); ++lineno) {
    if (line.empty() || line == "\r") continue;
    const auto fields = split(line);
    if (fields.size() != header.size())
      throw InputError(fmt::format("{}: line {}: {} values, the header has {} columns",
                                   file.string(), lineno, fields.size(), header.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double v = 0;
      const auto [end, ec] = std::from_chars(fields[c].data(), fields[c].data() + fields[c].size(), v);
      if (ec != std::errc() || end != fields[c].data() + fields[c].size())
        throw InputError(fmt::format("{}: line {}: column \"{}\": \"{}\" is not a number",
                                     file.string(), lineno, header[c], fields[c]));
      if (c == 0) {
        if (!p.time.empty() && v < p.time.back())
          throw InputError(fmt::format("{}: line {}: time {} is before the previous row's {}",
                                       file.string(), lineno, v, p.time.back()));
        p.time.push_back(v);
      } else {
        p.columns[c - 1].push_back(v);
      }
    }
  }
  return p;
}

ValveEvents valve_events(const ProbeSeries& p, const ProbeColumns& cols) {
  ValveEvents ev;
  const int dp = p.find(cols.pressure_difference);
  const int q = p.find(cols.flow);
  const int area = p.find(cols.orifice_area);
  ev.peak_pressure_difference = peak_abs(p, dp);
  ev.peak_flow = peak_abs(p, q);
  if (dp < 0) ev.notes.push_back(fmt::format("no \"{}\" column: no peak pressure difference",
                                             cols.pressure_difference));
  if (q < 0) ev.notes.push_back(fmt::format("no \"{}\" column: no peak flow", cols.flow));
  if (area < 0) {
    ev.notes.push_back(fmt::format("no \"{}\" column: no opening or closing times",
                                   cols.orifice_area));
    return ev;
  }
  const auto& a = p.columns[area];
  if (a.empty()) return ev;
  TimedValue max{a[0], p.time[0]};
  double min = a[0];
  for (std::size_t i = 1; i < a.size(); ++i) {
    if (a[i] > max.value) max = {a[i], p.time[i]};
    min = std::min(min, a[i]);
  }
  ev.max_orifice_area = max;
  if (!(max.value > min)) {
    ev.notes.push_back(fmt::format("the orifice area stays at {:.4g} m^2: the valve neither opens nor closes", min));
    return ev;
  }
  ValveCrossings c = valve_crossings(p.time, a, cols.open_fraction);
  ev.open_threshold = c.threshold;
  ev.opening_times = std::move(c.opening);
  ev.closing_times = std::move(c.closing);
  return ev;
}

}  // namespace fg
