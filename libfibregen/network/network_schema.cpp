// The version-1 network file as tables (network_schema.hpp): its fields, shapes and the
// setters that store each value, plus the memory policy for the big arrays.
#include "network/network_schema.hpp"

#include <algorithm>
#include <iterator>

#include <fmt/format.h>

#ifdef __linux__
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace fg::network_schema {
namespace {

// ---- memory for the big arrays ----------------------------------------------------------------
//
// The arrays are first touched while parsing, one page fault per 4 KiB. On the virtual
// machines this was measured on a fault costs ~40 us (first touch of 130 MB: 1.3 s, more than
// the parse itself), so ask for transparent huge pages. A hint: it changes nothing where THP
// is "always" or "never", and nothing for small arrays.

void hint_huge_pages(const void* data, std::size_t bytes) {
#ifdef __linux__
  constexpr std::size_t huge = std::size_t{2} << 20;
  if (bytes < 2 * huge) return;
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) & ~(page - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(page - 1);
  madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// The new storage gets the hint before the old entries move in: a page touched before the
// hint stays a 4 KiB page (growing 2e6 segments: 19000 page faults that way, 3200 this way).
template <class T>
void reserve(std::vector<T>& v, std::uint64_t n) {
  if (n <= v.capacity()) return;
  std::vector<T> bigger;
  bigger.reserve(static_cast<std::size_t>(n));
  hint_huge_pages(bigger.data(), bigger.capacity() * sizeof(T));
  bigger.insert(bigger.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  v.swap(bigger);
}

// push_back that grows geometrically through reserve(), so that new storage gets the hint.
template <class T>
T& append(std::vector<T>& v) {
  if (v.size() == v.capacity()) reserve(v, std::max<std::size_t>(1024, 2 * v.capacity()));
  return v.emplace_back();
}

// ---- the tables ---------------------------------------------------------------------------

void expect_text(const std::string& got, std::string_view want) {
  if (got != want) throw BadValue{fmt::format("expected \"{}\", got \"{}\"", want, got)};
}

constexpr Field root_fields[] = {
    {"format", {Want::string, Ctx::skip, [](Target&, std::size_t, Scalar& s) { expect_text(*s.text, network_format_name); }}},
    {"version", {Want::integer, Ctx::skip, [](Target&, std::size_t, Scalar& s) {
       if (s.index != network_format_version)
         throw BadValue{fmt::format("version {} is not supported (this reader reads version {})", s.index,
                                    network_format_version)};
     }}},
    {"units", {Want::string, Ctx::skip, [](Target&, std::size_t, Scalar& s) { expect_text(*s.text, "SI"); }}},
    {"source", {Want::object, Ctx::source}},
    {"materials", {Want::array, Ctx::materials}},
    {"regions", {Want::array, Ctx::regions}},
    {"points", {Want::array, Ctx::points}},
    {"segments", {Want::array, Ctx::segments}},
    {"elements", {Want::array, Ctx::elements}},
    {"chords", {Want::array, Ctx::chords}},
    {"tethers", {Want::array, Ctx::tethers}},
    {"beams", {Want::array, Ctx::beams}},  // optional (root_optional): added to version 1 by issue 8
};

// Bit k set: root_fields[k] may be absent. "beams" came after the first version-1 files, which
// stay valid and read as a network without bending.
constexpr std::uint32_t root_optional = 1u << 11;
static_assert(root_fields[11].name == "beams");

constexpr Field source_fields[] = {
    {"mesh", {Want::string, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.source.mesh = std::move(*s.text); }}},
    {"sha256", {Want::string, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.source.sha256 = std::move(*s.text); }}},
    {"generator", {Want::string, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.source.generator = std::move(*s.text); }}},
    {"config", {Want::object, Ctx::config}},
};

constexpr Field material_fields[] = {
    {"name", {Want::string, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.materials.back().name = std::move(*s.text); }}},
    {"E", {Want::number, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.materials.back().E = s.number; }}},
    {"thickness", {Want::number, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.materials.back().thickness = s.number; }}},
};

constexpr Field region_fields[] = {
    {"name", {Want::string, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.regions.back().name = std::move(*s.text); }}},
    {"material", {Want::index, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.regions.back().material = s.index; }}},
};

constexpr Field element_fields[] = {
    {"region", {Want::index, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.elements.back().region = s.index; }}},
    {"points", {Want::array, Ctx::element_points}},
    {"area", {Want::number, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.elements.back().area = s.number; }}},
    {"recon", {Want::array, Ctx::element_recon}},
};

constexpr Field chord_fields[] = {
    {"name", {Want::string, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.chords.back().name = std::move(*s.text); }}},
    {"E", {Want::number, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.chords.back().E = s.number; }}},
    {"area", {Want::number, Ctx::skip, [](Target& t, std::size_t, Scalar& s) { t.net.chords.back().area = s.number; }}},
    {"points", {Want::array, Ctx::chord_points}},
    {"segments", {Want::array, Ctx::chord_segments}},
};

void set_coordinate(Target& t, std::size_t, Scalar& s) { append(t.coords) = s.number; }
void set_segment_point(Target& t, std::size_t k, Scalar& s) { (k == 0 ? t.net.segments.back().i : t.net.segments.back().j) = s.index; }
void set_segment_stiffness(Target& t, std::size_t, Scalar& s) { t.net.segments.back().stiffness = s.number; }
void set_segment_rest_length(Target& t, std::size_t, Scalar& s) { t.net.segments.back().rest_length = s.number; }
void set_element_point(Target& t, std::size_t k, Scalar& s) { t.net.elements.back().points[k] = s.index; }
void set_element_recon(Target& t, std::size_t k, Scalar& s) { t.net.elements.back().recon[static_cast<Eigen::Index>(k)] = s.number; }
void set_tether_point(Target& t, std::size_t, Scalar& s) { t.net.tethers.back().point = s.index; }
void set_tether_anchor(Target& t, std::size_t k, Scalar& s) { t.net.tethers.back().anchor[static_cast<Eigen::Index>(k - 1)] = s.number; }
void set_tether_stiffness(Target& t, std::size_t, Scalar& s) { t.net.tethers.back().stiffness = s.number; }
void set_beam_point(Target& t, std::size_t k, Scalar& s) {
  Beam& b = t.net.beams.back();
  Index* const points[] = {&b.i, &b.k, &b.j, &b.frame};
  *points[k] = s.index;
}
void set_beam_stiffness(Target& t, std::size_t, Scalar& s) { t.net.beams.back().stiffness = s.number; }
void set_beam_curvature(Target& t, std::size_t k, Scalar& s) {
  t.net.beams.back().rest_curvature[static_cast<Eigen::Index>(k - 5)] = s.number;
}

constexpr Slot point_slots[] = {{Want::number, Ctx::skip, set_coordinate}, {Want::number, Ctx::skip, set_coordinate},
                                {Want::number, Ctx::skip, set_coordinate}};
constexpr Slot segment_slots[] = {{Want::index, Ctx::skip, set_segment_point}, {Want::index, Ctx::skip, set_segment_point},
                                  {Want::number, Ctx::skip, set_segment_stiffness},
                                  {Want::number, Ctx::skip, set_segment_rest_length}};
constexpr Slot tether_slots[] = {{Want::index, Ctx::skip, set_tether_point}, {Want::number, Ctx::skip, set_tether_anchor},
                                 {Want::number, Ctx::skip, set_tether_anchor}, {Want::number, Ctx::skip, set_tether_anchor},
                                 {Want::number, Ctx::skip, set_tether_stiffness}};
constexpr Slot beam_slots[] = {{Want::index, Ctx::skip, set_beam_point}, {Want::index, Ctx::skip, set_beam_point},
                               {Want::index, Ctx::skip, set_beam_point}, {Want::index, Ctx::skip, set_beam_point},
                               {Want::number, Ctx::skip, set_beam_stiffness},
                               {Want::number, Ctx::skip, set_beam_curvature},
                               {Want::number, Ctx::skip, set_beam_curvature},
                               {Want::number, Ctx::skip, set_beam_curvature}};
constexpr Slot element_point_slots[] = {
    {Want::index, Ctx::skip, set_element_point}, {Want::index, Ctx::skip, set_element_point},
    {Want::index, Ctx::skip, set_element_point}, {Want::index, Ctx::skip, set_element_point},
    {Want::index, Ctx::skip, set_element_point}};
constexpr Slot element_recon_slots[] = {{Want::number, Ctx::skip, set_element_recon},
                                        {Want::number, Ctx::skip, set_element_recon},
                                        {Want::number, Ctx::skip, set_element_recon}};
constexpr Slot document_slots[] = {{Want::object, Ctx::root}};

constexpr std::array<Schema, num_contexts> make_schemas() {
  std::array<Schema, num_contexts> s{};
  auto at = [&](Ctx c) -> Schema& { return s[static_cast<std::size_t>(c)]; };
  at(Ctx::document) = {.positions = document_slots, .shape = "one object"};
  at(Ctx::root) = {.fields = root_fields, .optional = root_optional};
  at(Ctx::source) = {.fields = source_fields, .optional = 1u << 3};  // config is optional
  at(Ctx::material) = {.fields = material_fields,
                       .open = [](Target& t, std::uint64_t) { t.net.materials.emplace_back(); }};
  at(Ctx::region) = {.fields = region_fields,
                     .open = [](Target& t, std::uint64_t) { t.net.regions.emplace_back(); }};
  at(Ctx::element) = {.fields = element_fields,
                      .open = [](Target& t, std::uint64_t) { append(t.net.elements); }};
  at(Ctx::chord) = {.fields = chord_fields,
                    .open = [](Target& t, std::uint64_t) { t.net.chords.emplace_back(); }};
  at(Ctx::materials) = {.each = {Want::object, Ctx::material}};
  at(Ctx::regions) = {.each = {Want::object, Ctx::region}};
  // min_entry_bytes: a point is at least 4 bytes of CBOR (header + 3 one-byte numbers), a
  // segment 5, a tether 6, a beam 9, an element 38 (its four keys alone take 24).
  at(Ctx::points) = {.each = {Want::array, Ctx::point},
                     .open = [](Target& t, std::uint64_t n) { reserve(t.coords, 3 * n); },
                     .min_entry_bytes = 4};
  at(Ctx::segments) = {.each = {Want::array, Ctx::segment},
                       .open = [](Target& t, std::uint64_t n) { reserve(t.net.segments, n); },
                       .min_entry_bytes = 5};
  at(Ctx::elements) = {.each = {Want::object, Ctx::element},
                       .open = [](Target& t, std::uint64_t n) { reserve(t.net.elements, n); },
                       .min_entry_bytes = 38};
  at(Ctx::chords) = {.each = {Want::object, Ctx::chord}};
  at(Ctx::tethers) = {.each = {Want::array, Ctx::tether},
                      .open = [](Target& t, std::uint64_t n) { reserve(t.net.tethers, n); },
                      .min_entry_bytes = 6};
  at(Ctx::beams) = {.each = {Want::array, Ctx::beam},
                    .open = [](Target& t, std::uint64_t n) { reserve(t.net.beams, n); },
                    .min_entry_bytes = 9};
  at(Ctx::point) = {.positions = point_slots, .shape = "3 numbers [x, y, z]"};
  at(Ctx::segment) = {.positions = segment_slots, .shape = "4 entries [i, j, stiffness, rest_length]",
                      .open = [](Target& t, std::uint64_t) { append(t.net.segments); }};
  at(Ctx::tether) = {.positions = tether_slots, .shape = "5 entries [point, ax, ay, az, stiffness]",
                     .open = [](Target& t, std::uint64_t) { append(t.net.tethers); }};
  at(Ctx::beam) = {.positions = beam_slots, .shape = "8 values [i, k, j, frame, stiffness, c_t, c_w, c_n]",
                   .open = [](Target& t, std::uint64_t) { append(t.net.beams); }};
  at(Ctx::element_points) = {.positions = element_point_slots, .shape = "5 point indices [a1, a3, b1, b3, c]"};
  at(Ctx::element_recon) = {.positions = element_recon_slots, .shape = "3 numbers [alpha, beta, gamma]"};
  at(Ctx::chord_points) = {
      .each = {Want::index, Ctx::skip, [](Target& t, std::size_t, Scalar& v) { t.net.chords.back().points.push_back(v.index); }},
      .open = [](Target& t, std::uint64_t n) { reserve(t.net.chords.back().points, n); }};
  at(Ctx::chord_segments) = {
      .each = {Want::index, Ctx::skip, [](Target& t, std::size_t, Scalar& v) { t.net.chords.back().segments.push_back(v.index); }},
      .open = [](Target& t, std::uint64_t n) { reserve(t.net.chords.back().segments, n); }};
  return s;  // config and skip have no schema: the handler treats them apart
}

}  // namespace

constinit const std::array<Schema, num_contexts> schemas = make_schemas();

std::string describe_want(const Slot& slot) {
  switch (slot.want) {
    case Want::string: return "a string";
    case Want::number: return "a number";
    case Want::index: return "an integer index";
    case Want::integer: return "an integer";
    case Want::object: return "an object";
    case Want::array: {
      const auto shape = schema_of(slot.child).shape;
      return shape.empty() ? "an array" : fmt::format("an array of {}", shape);
    }
  }
  return "a value";
}

Network finish(Target& t) {
  const auto num_points = static_cast<Eigen::Index>(t.coords.size() / 3);
  t.net.points.resize(3, num_points);
  hint_huge_pages(t.net.points.data(), t.coords.size() * sizeof(double));
  t.net.points = Eigen::Map<const Eigen::Matrix3Xd>(t.coords.data(), 3, num_points);
  std::vector<double>().swap(t.coords);
  return std::move(t.net);
}

}  // namespace fg::network_schema
