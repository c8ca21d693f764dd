#include "output/results_folder.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <charconv>
#include <sstream>
#include <stdexcept>

namespace ib {
namespace {

namespace fs = std::filesystem;

constexpr const char* log_header =
    "#     step         time [s]   max|u| [m/s]          CFL  E_kinetic [J]  E_elastic [J]";

// Keeps the lines of `file` for which keep(line) holds (and the first `header_lines`),
// rewriting it atomically.
template <class Keep>
void trim_file(const fs::path& file, std::size_t header_lines, Keep keep) {
  if (!fs::exists(file)) return;
  std::ifstream in(file);
  std::ostringstream kept;
  std::string line;
  for (std::size_t n = 0; std::getline(in, line); ++n)
    if (n < header_lines || keep(line)) kept << line << '\n';
  in.close();
  auto tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << kept.str();
    if (!out.flush()) throw std::runtime_error(fmt::format("{}: cannot rewrite", file.string()));
  }
  fs::rename(tmp, file);
}

// The leading number of a line ("" or unparsable: nullopt).
template <class T>
std::optional<T> leading(const std::string& line) {
  const auto begin = line.find_first_not_of(' ');
  if (begin == std::string::npos) return std::nullopt;
  T v{};
  const auto [p, ec] = std::from_chars(line.data() + begin, line.data() + line.size(), v);
  if (ec != std::errc()) return std::nullopt;
  return v;
}

// The comma-separated numbers of a probes.csv row; nullopt unless there are exactly n.
std::optional<std::vector<double>> parse_row(const std::string& line, std::size_t n) {
  std::vector<double> v;
  const char* p = line.data();
  const char* end = p + line.size();
  while (p < end) {
    double x = 0.0;
    const auto [q, ec] = std::from_chars(p, end, x);
    if (ec != std::errc() || (q != end && *q != ',')) return std::nullopt;
    v.push_back(x);
    p = q == end ? q : q + 1;
  }
  if (v.size() != n) return std::nullopt;
  return v;
}

std::int64_t step_of_file(const fs::path& p) {
  const auto stem = p.stem().string();  // frame_000000123
  const auto us = stem.rfind('_');
  return us == std::string::npos ? -1 : leading<std::int64_t>(stem.substr(us + 1)).value_or(-1);
}

}  // namespace

std::string format_log_row(const LogRow& r) {
  return fmt::format("{:10d} {:16.9e} {:14.6e} {:12.4e} {:14.6e} {:14.6e}", r.step, r.time,
                     r.max_speed, r.cfl, r.kinetic, r.elastic);
}

ResultsFolder::ResultsFolder(fs::path dir, std::vector<std::string> probe_columns,
                             std::optional<std::int64_t> resume_step, double resume_time)
    : dir_(std::move(dir)), num_probe_columns_(probe_columns.size()) {
  fs::create_directories(dir_ / "frames");
  fs::create_directories(dir_ / "snapshots");
  const auto probes_file = dir_ / "probes.csv";
  const auto log_file = dir_ / "log.txt";
  if (resume_step) {
    const auto last = *resume_step;
    for (const auto* sub : {"frames", "snapshots"})
      for (const auto& e : fs::directory_iterator(dir_ / sub))
        if (step_of_file(e.path()) > last) fs::remove(e.path());
    trim_file(probes_file, 1, [&](const std::string& l) {
      const auto t = leading<double>(l);
      const bool keep = t && *t <= resume_time;
      if (keep)
        if (auto row = parse_row(l, num_probe_columns_ + 1)) kept_probe_rows_.push_back(std::move(*row));
      return keep;
    });
    trim_file(log_file, 1, [&](const std::string& l) {
      const auto s = leading<std::int64_t>(l);
      return s && *s <= last;
    });
  }
  const bool fresh_probes = !resume_step || !fs::exists(probes_file);
  const bool fresh_log = !resume_step || !fs::exists(log_file);
  probes_.open(probes_file, fresh_probes ? std::ios::trunc : std::ios::app);
  log_.open(log_file, fresh_log ? std::ios::trunc : std::ios::app);
  if (!probes_ || !log_)
    throw std::runtime_error(fmt::format("{}: cannot write the results folder", dir_.string()));
  if (fresh_probes) {
    probes_ << "time";
    for (const auto& c : probe_columns) probes_ << ',' << c;
    probes_ << '\n' << std::flush;
  }
  if (fresh_log) log_ << log_header << '\n' << std::flush;
}

fs::path ResultsFolder::snapshot_path(std::int64_t step) const {
  return dir_ / "snapshots" / fmt::format("fluid_{:09d}.vti", step);
}

void ResultsFolder::write_frame(const fg::Frame& frame) const {
  fg::write_frame(dir_ / "frames" / fg::frame_file_name(frame.step), frame);
}

void ResultsFolder::add_probe_row(double time, const std::vector<double>& values) {
  if (values.size() != num_probe_columns_)
    throw std::logic_error("add_probe_row: wrong number of values");
  // 17 significant digits: the values read back bit for bit.
  probes_ << fmt::format("{:.17g}", time);
  for (const double v : values) probes_ << fmt::format(",{:.17g}", v);
  probes_ << '\n' << std::flush;
}

void ResultsFolder::add_log_row(const LogRow& row) { log_ << format_log_row(row) << '\n' << std::flush; }

void ResultsFolder::write_run_json(const nlohmann::json& run) const {
  const auto file = run_json_path();
  auto tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << run.dump(2) << '\n';
    if (!out.flush()) throw std::runtime_error(fmt::format("{}: cannot write", tmp.string()));
  }
  fs::rename(tmp, file);
}

}  // namespace ib
