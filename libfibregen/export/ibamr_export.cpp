#include "export/ibamr_export.hpp"

#include "network/atomic_file.hpp"
#include "network/input_error.hpp"

#include <fmt/format.h>

#include <iterator>
#include <string>

namespace fg {
namespace {

std::filesystem::path with_suffix(const std::filesystem::path& prefix, const char* suffix) {
  std::filesystem::path p = prefix;
  p += suffix;
  return p;
}

}  // namespace

void write_ibamr_structure(const std::filesystem::path& prefix, const Network& network) {
  for (const Tether& t : network.tethers)
    if ((t.anchor - network.points.col(t.point)).norm() > 0)
      throw InputError(fmt::format("{}{}: tether of point {} is anchored away from the point's position; "
                                   "IBAMR targets anchor at the initial position", prefix.string(), ibamr_suffixes[2], t.point));
  // {:.17g} round-trips doubles exactly.
  write_file_atomically(with_suffix(prefix, ibamr_suffixes[0]), [&](std::ostream& out) {
    fmt::memory_buffer b;
    fmt::format_to(std::back_inserter(b), "{}\n", network.num_points());
    for (Index k = 0; k < network.num_points(); ++k)
      fmt::format_to(std::back_inserter(b), "{:.17g} {:.17g} {:.17g}\n", network.points(0, k), network.points(1, k),
                     network.points(2, k));
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  });
  write_file_atomically(with_suffix(prefix, ibamr_suffixes[1]), [&](std::ostream& out) {
    fmt::memory_buffer b;
    fmt::format_to(std::back_inserter(b), "{}\n", network.segments.size());
    for (const Segment& s : network.segments)
      fmt::format_to(std::back_inserter(b), "{} {} {:.17g} {:.17g}\n", s.i, s.j, s.stiffness, s.rest_length);
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  });
  write_file_atomically(with_suffix(prefix, ibamr_suffixes[2]), [&](std::ostream& out) {
    fmt::memory_buffer b;
    fmt::format_to(std::back_inserter(b), "{}\n", network.tethers.size());
    for (const Tether& t : network.tethers) fmt::format_to(std::back_inserter(b), "{} {:.17g}\n", t.point, t.stiffness);
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  });
}

}  // namespace fg
