// The network reader: nlohmann's SAX parser (JSON or CBOR) feeding a small schema-driven
// handler that writes straight into the Network's vectors. No DOM is built, the file is
// read in 1 MiB chunks, and a container's claimed size (CBOR headers carry one) is checked
// against the file size before anything is reserved.
//
// The handler keeps a stack of open containers. Each has a schema (network_schema.hpp): an
// object lists its fields, an array the slot of each entry. A scalar event is converted to
// what its slot wants and handed to the slot's setter; a container event pushes the slot's
// child. The JSON path of any value is rebuilt from the stack, only when a message needs it.
#include "network/chunked_file.hpp"
#include "network/input_error.hpp"
#include "network/json_sax_lexer.hpp"
#include "network/network_codec.hpp"
#include "network/network_schema.hpp"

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

namespace fg {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using namespace network_schema;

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

  // From JsonSaxLexer: a syntax error at a line and column of the file.
  [[noreturn]] void syntax_error(std::uint64_t line, std::uint64_t column, std::string_view what) const {
    fail(value_path(), fmt::format("not valid JSON: syntax error at line {}, column {}: {}", line, column, what));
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
      case Raw::floating: {  // 1.0, not 1: "expected an integer, got 1" would puzzle
        std::string text = fmt::format("{}", raw.d);
        if (text.find_first_of(".en") == std::string::npos) text += ".0";
        return text;
      }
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
  // JSON through our own lexer (json_sax_lexer.hpp says why), CBOR through nlohmann's.
  const bool parsed = encoding == NetworkEncoding::json
                          ? JsonSaxLexer(input, *sax).parse()
                          : json::sax_parse(ByteIterator(input), ByteIterator(), sax.get(),
                                            json::input_format_t::cbor, /*strict=*/true);
  if (!parsed) throw InputError(fmt::format("{}: not a valid network file", file.string()));  // not reached: errors throw

  return finish(sax->target());
}

}  // namespace fg
