#pragma once
// Private to the network reader: the structure of a version-1 network file as data
// (docs/network-format.md). Each container kind (Ctx) has a Schema: an object lists its
// fields, an array the slot of each entry; a slot says what the value must be and, for a
// scalar, which setter stores it in the Network under construction. network_reader.cpp
// walks these tables while nlohmann's SAX parser streams the file.

#include "network/network.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fg::network_schema {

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
  materials, regions, points, segments, elements, chords, tethers, beams,  // arrays of entries
  point, segment, tether, beam, element_points, element_recon, chord_points, chord_segments,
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

inline constexpr std::uint64_t unknown_size = std::numeric_limits<std::size_t>::max();

inline constexpr std::size_t num_contexts = static_cast<std::size_t>(Ctx::skip) + 1;

// Indexed by Ctx; config and skip have empty schemas (the reader treats them apart).
extern const std::array<Schema, num_contexts> schemas;

inline const Schema& schema_of(Ctx ctx) { return schemas[static_cast<std::size_t>(ctx)]; }

// The network read into `t`, its points moved into the 3 x N matrix.
Network finish(Target& t);

// "a number", "an array of 3 numbers [x, y, z]", ...: what a slot wants, for messages.
std::string describe_want(const Slot& slot);

}  // namespace fg::network_schema
