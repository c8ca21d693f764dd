// The network reader: nlohmann's SAX parser (JSON or CBOR) feeding a small schema-driven
// handler that writes straight into the Network's vectors. No DOM is built, the file is
// read in 1 MiB chunks, and a container's claimed size (CBOR headers carry one) is checked
// against the file size before anything is reserved.
//
// The handler keeps a stack of open containers. Each has a schema (below): an object lists
// its fields, an array the slot of each entry. A scalar event is converted to what its slot
// wants and handed to the slot's setter; a container event pushes the slot's child. The JSON
// path of any value is rebuilt from the stack, but only when a message needs it.
#include "network/input_error.hpp"
#include "network/network_codec.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#ifdef __linux__
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace fg {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// ---- input: a file read in chunks, seen by nlohmann's adapter as a range of chars ------------

class ChunkedFile {
 public:
  explicit ChunkedFile(const fs::path& file) : buffer_(std::size_t{1} << 20) {
    std::error_code ec;
    size_ = fs::file_size(file, ec);
    if (ec || !(f_ = std::fopen(file.c_str(), "rb")))
      throw InputError(fmt::format("{}: cannot open network file", file.string()));
    pos_ = end_ = buffer_.data();
  }
  ~ChunkedFile() { std::fclose(f_); }
  ChunkedFile(const ChunkedFile&) = delete;
  ChunkedFile& operator=(const ChunkedFile&) = delete;

  std::uint64_t size() const { return size_; }
  bool at_end() { return pos_ == end_ && !refill(); }
  char get() const { return *pos_; }
  void advance() { ++pos_; }

 private:
  [[gnu::noinline]] bool refill() {
    const std::size_t n = std::fread(buffer_.data(), 1, buffer_.size(), f_);
    pos_ = buffer_.data();
    end_ = pos_ + n;
    return n > 0;
  }

  std::vector<char> buffer_;
  std::FILE* f_ = nullptr;
  std::uint64_t size_ = 0;
  const char* pos_ = nullptr;
  const char* end_ = nullptr;
};

// An input iterator over a ChunkedFile; the default-constructed one is the end.
class ByteIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;

  ByteIterator() = default;
  explicit ByteIterator(ChunkedFile& file) : file_(&file) {}
  char operator*() const { return file_->get(); }
  ByteIterator& operator++() {
    file_->advance();
    return *this;
  }
  ByteIterator operator++(int) {
    ByteIterator before = *this;
    file_->advance();
    return before;
  }
  // nlohmann compares a position with the end only: test the end (no file) first.
  friend bool operator==(const ByteIterator& a, const ByteIterator& b) {
    if (!b.file_) return !a.file_ || a.file_->at_end();
    if (!a.file_) return b.file_->at_end();
    return a.file_ == b.file_;
  }

 private:
  ChunkedFile* file_ = nullptr;
};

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

template <class T>
void reserve(std::vector<T>& v, std::uint64_t n) {
  if (n <= v.capacity()) return;
  v.reserve(static_cast<std::size_t>(n));
  hint_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// push_back that grows geometrically through reserve(), so that new storage gets the hint.
template <class T>
T& append(std::vector<T>& v) {
  if (v.size() == v.capacity()) reserve(v, std::max<std::size_t>(1024, 2 * v.capacity()));
  return v.emplace_back();
}

// ---- the schema ---------------------------------------------------------------------------

// Where values go while parsing. Points are collected flat and moved into the 3 x N matrix
// at the end (their number is unknown until then in JSON).
struct Target {
  Network net;
  std::vector<double> coords;
};

// A scalar converted to what its slot wants.
struct Scalar {
  double number = 0.0;
  Index index = 0;
  std::string* text = nullptr;
};

// Thrown by setters that check a value (format, version, units); the handler adds the path.
struct BadValue {
  std::string what;
};

enum class Want : std::uint8_t { string, number, index, integer, object, array };

enum class Ctx : std::uint8_t {
  document,  // the whole file: holds one value, the root object
  root, source, material, region, element, chord,  // objects
  materials, regions, points, segments, elements, chords, tethers,  // arrays of entries
  point, segment, tether, element_points, element_recon, chord_points, chord_segments,
  config,  // source.config: any JSON object, kept as text
  skip,    // the value of a field this reader does not know
};

using Setter = void (*)(Target&, std::size_t position, Scalar&);

struct Slot {
  Want want;
  Ctx child = Ctx::skip;     // for objects and arrays
  Setter set = nullptr;      // for scalars
};

struct Field {
  std::string_view name;
  Slot slot;
};

// Called when a container opens, with the number of entries it claims (CBOR) or npos (JSON);
// `bound` is that claim capped by what the file's size allows, safe to reserve.
using Opener = void (*)(Target&, std::uint64_t bound);

struct Schema {
  std::span<const Field> fields{};  // objects: the fields, all required unless
  std::uint32_t optional = 0;       //   their bit is set here
  std::span<const Slot> positions{};  // fixed-size arrays: the slot of each entry
  Slot each{Want::number};          // other arrays: the slot of every entry
  std::string_view shape{};         // fixed-size arrays, for messages
  Opener open = nullptr;
  std::uint64_t min_entry_bytes = 1;  // the fewest bytes one entry takes in CBOR
  bool is_object() const { return !fields.empty(); }
};

constexpr std::uint64_t unknown_size = std::numeric_limits<std::size_t>::max();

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
};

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

constexpr Slot point_slots[] = {{Want::number, Ctx::skip, set_coordinate}, {Want::number, Ctx::skip, set_coordinate},
                                {Want::number, Ctx::skip, set_coordinate}};
constexpr Slot segment_slots[] = {{Want::index, Ctx::skip, set_segment_point}, {Want::index, Ctx::skip, set_segment_point},
                                  {Want::number, Ctx::skip, set_segment_stiffness},
                                  {Want::number, Ctx::skip, set_segment_rest_length}};
constexpr Slot tether_slots[] = {{Want::index, Ctx::skip, set_tether_point}, {Want::number, Ctx::skip, set_tether_anchor},
                                 {Want::number, Ctx::skip, set_tether_anchor}, {Want::number, Ctx::skip, set_tether_anchor},
                                 {Want::number, Ctx::skip, set_tether_stiffness}};
constexpr Slot element_point_slots[] = {
    {Want::index, Ctx::skip, set_element_point}, {Want::index, Ctx::skip, set_element_point},
    {Want::index, Ctx::skip, set_element_point}, {Want::index, Ctx::skip, set_element_point},
    {Want::index, Ctx::skip, set_element_point}};
constexpr Slot element_recon_slots[] = {{Want::number, Ctx::skip, set_element_recon},
                                        {Want::number, Ctx::skip, set_element_recon},
                                        {Want::number, Ctx::skip, set_element_recon}};
constexpr Slot document_slots[] = {{Want::object, Ctx::root}};

constexpr std::array<Schema, static_cast<std::size_t>(Ctx::skip) + 1> make_schemas() {
  std::array<Schema, static_cast<std::size_t>(Ctx::skip) + 1> s{};
  auto at = [&](Ctx c) -> Schema& { return s[static_cast<std::size_t>(c)]; };
  at(Ctx::document) = {.positions = document_slots, .shape = "one object"};
  at(Ctx::root) = {.fields = root_fields};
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
  // segment 5, a tether 6, an element 38 (its four keys alone take 24).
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
  at(Ctx::point) = {.positions = point_slots, .shape = "3 numbers [x, y, z]"};
  at(Ctx::segment) = {.positions = segment_slots, .shape = "4 entries [i, j, stiffness, rest_length]",
                      .open = [](Target& t, std::uint64_t) { append(t.net.segments); }};
  at(Ctx::tether) = {.positions = tether_slots, .shape = "5 entries [point, ax, ay, az, stiffness]",
                     .open = [](Target& t, std::uint64_t) { append(t.net.tethers); }};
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

constexpr auto schemas = make_schemas();

const Schema& schema_of(Ctx ctx) { return schemas[static_cast<std::size_t>(ctx)]; }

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

// ---- source.config: a small DOM for this one subtree ----------------------------------------

class SubtreeBuilder {
 public:
  void open(json container) {
    if (stack_.empty()) {
      root_ = std::move(container);
      stack_.push_back(&root_);
      return;
    }
    stack_.push_back(&add(std::move(container)));
  }
  void key(std::string k) { key_ = std::move(k); }
  void value(json v) { add(std::move(v)); }
  void close() { stack_.pop_back(); }
  bool done() const { return stack_.empty(); }
  std::size_t depth() const { return stack_.size(); }
  std::string text() const { return root_.dump(); }

 private:
  json& add(json v) {
    json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(v));
      return top.back();  // stays valid: nothing is added to `top` while this child is open
    }
    return top[key_] = std::move(v);
  }

  json root_;
  std::vector<json*> stack_;
  std::string key_;
};

// ---- the SAX handler -------------------------------------------------------------------------

class NetworkSax {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  NetworkSax(std::string file, NetworkEncoding encoding, std::uint64_t file_bytes)
      : file_(std::move(file)), encoding_(encoding), file_bytes_(file_bytes) {
    stack_.push_back({Ctx::document});
  }

  Target& target() { return target_; }

  // A raw scalar event, before conversion.
  struct Raw {
    enum Kind : std::uint8_t { null, boolean, integer, unsigned_integer, floating, string, binary } kind;
    std::int64_t i = 0;
    std::uint64_t u = 0;
    double d = 0.0;
    std::string* s = nullptr;
  };

  bool null() { return scalar({Raw::null}); }
  bool boolean(bool b) { return scalar({Raw::boolean, b}); }
  bool number_integer(number_integer_t i) { return scalar({Raw::integer, i}); }
  bool number_unsigned(number_unsigned_t u) { return scalar({Raw::unsigned_integer, 0, u}); }
  bool number_float(number_float_t d, const string_t&) { return scalar({Raw::floating, 0, 0, d}); }
  bool string(string_t& s) { return scalar({Raw::string, 0, 0, 0.0, &s}); }
  bool binary(binary_t&) { return scalar({Raw::binary}); }
  bool start_object(std::size_t n) { return open(false, n); }
  bool start_array(std::size_t n) { return open(true, n); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(string_t& k) {
    Level& top = stack_.back();
    if (top.ctx == Ctx::config) {
      config_.key(k);
      return true;
    }
    if (top.ctx == Ctx::skip) return true;
    const auto fields = schema_of(top.ctx).fields;
    const auto it = std::find_if(fields.begin(), fields.end(), [&](const Field& f) { return f.name == k; });
    if (it == fields.end()) {
      top.field = unknown_field;
      top.unknown_key = k;
      return true;
    }
    top.field = static_cast<int>(it - fields.begin());
    const std::uint32_t bit = 1u << top.field;
    if (top.seen & bit) fail(value_path(), "this field appears more than once");
    top.seen |= bit;
    return true;
  }

  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    // nlohmann's message starts with "[json.exception.parse_error.101] "; drop that tag.
    std::string_view what = e.what();
    if (const auto close = what.find("] "); what.starts_with("[json.exception") && close != what.npos)
      what.remove_prefix(close + 2);
    fail(value_path(), fmt::format("not valid {}: {}", encoding_ == NetworkEncoding::json ? "JSON" : "CBOR", what));
  }

 private:
  static constexpr std::size_t max_depth = 256;
  static constexpr int no_field = -1;
  static constexpr int unknown_field = -2;

  struct Level {
    Ctx ctx;
    int field = no_field;      // objects: the field whose value comes next
    std::uint32_t seen = 0;    // objects: bit k set once fields[k] was read
    std::uint64_t count = 0;   // arrays: the index of the next entry
    std::string unknown_key{};  // objects: the key of a skipped field (for paths)
  };

  [[noreturn]] void fail(const std::string& path, std::string_view what) const {
    if (path.empty()) throw InputError(fmt::format("{}: {}", file_, what));
    throw InputError(fmt::format("{}: {}: {}", file_, path, what));
  }

  // The path of the value at the current position inside levels [1, depth) of the stack.
  std::string path(std::size_t depth) const {
    std::string p;
    for (std::size_t k = 1; k < depth; ++k) {
      const Level& level = stack_[k];
      if (level.ctx == Ctx::config || level.ctx == Ctx::skip) break;
      const Schema& schema = schema_of(level.ctx);
      if (!schema.is_object()) {
        p += fmt::format("[{}]", level.count);
      } else if (level.field != no_field) {
        if (!p.empty()) p += '.';
        p += level.field == unknown_field ? level.unknown_key
                                          : std::string(schema.fields[static_cast<std::size_t>(level.field)].name);
      }
    }
    return p;
  }
  std::string value_path() const { return path(stack_.size()); }      // the value being read
  std::string container_path() const { return path(stack_.size() - 1); }  // the open container

  // The slot of the next value in the open container; nullptr for a field to be skipped.
  const Slot* next_slot() const {
    const Level& top = stack_.back();
    const Schema& schema = schema_of(top.ctx);
    if (schema.is_object()) {
      if (top.field == unknown_field) return nullptr;
      return &schema.fields[static_cast<std::size_t>(top.field)].slot;
    }
    if (schema.positions.empty()) return &schema.each;
    if (top.count >= schema.positions.size())
      fail(container_path(), fmt::format("expected an array of {}, got more entries", schema.shape));
    return &schema.positions[top.count];
  }

  // After a value of the open container was read.
  void next_entry() {
    Level& top = stack_.back();
    ++top.count;
    top.field = no_field;
  }

  bool scalar(const Raw& raw) {
    Level& top = stack_.back();
    if (top.ctx == Ctx::config) {
      config_.value(to_json(raw));
      return true;
    }
    if (top.ctx == Ctx::skip) return true;
    const Slot* slot = next_slot();
    if (slot) {
      Scalar value = convert(raw, *slot);
      try {
        slot->set(target_, top.count, value);
      } catch (const BadValue& bad) {
        fail(value_path(), bad.what);
      }
    }
    next_entry();
    return true;
  }

  Scalar convert(const Raw& raw, const Slot& slot) const {
    Scalar v;
    switch (slot.want) {
      case Want::number:
        if (raw.kind == Raw::floating) v.number = raw.d;
        else if (raw.kind == Raw::integer) v.number = static_cast<double>(raw.i);
        else if (raw.kind == Raw::unsigned_integer) v.number = static_cast<double>(raw.u);
        else break;
        return v;
      case Want::index:
      case Want::integer:
        if (raw.kind == Raw::integer) {
          v.index = raw.i;
        } else if (raw.kind == Raw::unsigned_integer) {
          if (raw.u > static_cast<std::uint64_t>(std::numeric_limits<Index>::max()))
            fail(value_path(), fmt::format("integer {} is too large", raw.u));
          v.index = static_cast<Index>(raw.u);
        } else {
          break;
        }
        return v;
      case Want::string:
        if (raw.kind != Raw::string) break;
        v.text = raw.s;
        return v;
      case Want::object:
      case Want::array: break;
    }
    fail(value_path(), fmt::format("expected {}, got {}", describe_want(slot), describe(raw)));
  }

  static std::string describe(const Raw& raw) {
    switch (raw.kind) {
      case Raw::null: return "null";
      case Raw::boolean: return raw.i ? "true" : "false";
      case Raw::integer: return fmt::format("{}", raw.i);
      case Raw::unsigned_integer: return fmt::format("{}", raw.u);
      case Raw::floating: return fmt::format("{}", raw.d);
      case Raw::string: {
        const std::string& s = *raw.s;
        return s.size() <= 40 ? fmt::format("the string \"{}\"", s)
                              : fmt::format("the string \"{}...\"", s.substr(0, 40));
      }
      case Raw::binary: return "a byte string";
    }
    return "a value";
  }

  static json to_json(const Raw& raw) {
    switch (raw.kind) {
      case Raw::null: return nullptr;
      case Raw::boolean: return raw.i != 0;
      case Raw::integer: return raw.i;
      case Raw::unsigned_integer: return raw.u;
      case Raw::floating: return raw.d;
      case Raw::string: return *raw.s;
      case Raw::binary: return json::binary({});
    }
    return nullptr;
  }

  bool open(bool is_array, std::size_t n) {
    // nlohmann's CBOR reader recurses per nesting level: stop a hostile file before the
    // call stack overflows. Version 1 nests 4 levels; configs and extra fields a few more.
    if (stack_.size() + config_.depth() > max_depth)
      fail(value_path(), fmt::format("nested more than {} levels deep", max_depth));
    const Ctx here = stack_.back().ctx;
    if (here == Ctx::config) {
      config_.open(is_array ? json::array() : json::object());
      return true;
    }
    const Slot* slot = here == Ctx::skip ? nullptr : next_slot();
    if (!slot) {
      stack_.push_back({Ctx::skip});
      return true;
    }
    if (slot->want != (is_array ? Want::array : Want::object))
      fail(value_path(), fmt::format("expected {}, got {}", describe_want(*slot), is_array ? "an array" : "an object"));
    // Sizes before allocation: CBOR headers claim a length, which no file can exceed in bytes.
    const std::uint64_t claimed = n;
    if (claimed != unknown_size && claimed > file_bytes_)
      fail(value_path(), fmt::format("claims {} entries, more than the file's {} bytes can hold", claimed, file_bytes_));
    const Schema& schema = schema_of(slot->child);
    if (!schema.positions.empty() && claimed != unknown_size && claimed != schema.positions.size())
      fail(value_path(), fmt::format("expected an array of {}, got {} entries", schema.shape, claimed));
    stack_.push_back({slot->child});
    if (slot->child == Ctx::config) config_.open(json::object());
    if (schema.open) {
      const std::uint64_t bound =
          claimed == unknown_size ? 0 : std::min(claimed, file_bytes_ / schema.min_entry_bytes);
      schema.open(target_, bound);
    }
    return true;
  }

  bool close() {
    const Level& top = stack_.back();
    if (top.ctx == Ctx::config) {
      config_.close();
      if (!config_.done()) return true;
      target_.net.source.config = config_.text();
    } else if (top.ctx != Ctx::skip) {
      check_complete(top);
    }
    stack_.pop_back();
    if (stack_.back().ctx != Ctx::skip) next_entry();
    return true;
  }

  void check_complete(const Level& top) const {
    const Schema& schema = schema_of(top.ctx);
    if (schema.is_object()) {
      const std::uint32_t all = (1u << schema.fields.size()) - 1;
      const std::uint32_t missing = all & ~schema.optional & ~top.seen;
      if (missing) {
        const auto k = static_cast<std::size_t>(std::countr_zero(missing));
        fail(container_path(), fmt::format("missing required field \"{}\"", schema.fields[k].name));
      }
    } else if (!schema.positions.empty() && top.count != schema.positions.size()) {
      fail(container_path(), fmt::format("expected an array of {}, got {} entries", schema.shape, top.count));
    }
  }

  std::string file_;
  NetworkEncoding encoding_;
  std::uint64_t file_bytes_;
  std::vector<Level> stack_;
  Target target_;
  SubtreeBuilder config_;
};

}  // namespace

NetworkEncoding network_encoding(const fs::path& file) {
  const auto ext = file.extension().string();
  if (ext == ".json") return NetworkEncoding::json;
  if (ext == ".cbor") return NetworkEncoding::cbor;
  throw InputError(fmt::format("{}: unknown network file extension \"{}\" (expected .json or .cbor)",
                               file.string(), ext));
}

Network parse_network(const fs::path& file, NetworkEncoding encoding) {
  ChunkedFile input(file);
  auto sax = std::make_unique<NetworkSax>(file.string(), encoding, input.size());
  const auto format = encoding == NetworkEncoding::json ? json::input_format_t::json : json::input_format_t::cbor;
  if (!json::sax_parse(ByteIterator(input), ByteIterator(), sax.get(), format, /*strict=*/true))
    throw InputError(fmt::format("{}: not a valid network file", file.string()));  // not reached: errors throw

  Target& t = sax->target();
  const auto num_points = static_cast<Eigen::Index>(t.coords.size() / 3);
  t.net.points.resize(3, num_points);
  hint_huge_pages(t.net.points.data(), t.coords.size() * sizeof(double));
  t.net.points = Eigen::Map<const Eigen::Matrix3Xd>(t.coords.data(), 3, num_points);
  std::vector<double>().swap(t.coords);
  return std::move(t.net);
}

}  // namespace fg
