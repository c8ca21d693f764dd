// The network writer: one traversal of the Network in the order of docs/network-format.md,
// emitted either as JSON text or as CBOR bytes, streamed through a 1 MiB buffer with no DOM.
//
// Exactness: JSON numbers are std::to_chars' shortest form, which reads back (strtod) to the
// same double; a ".0" is appended when that form looks like an integer so that -0.0 and
// 5400000.0 stay doubles. CBOR stores a double as float32 when that is exact (same bits
// back), else as float64.
#include "network/network_codec.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string_view>
#include <system_error>
#include <vector>

namespace fg {
namespace {

using nlohmann::json;

class OutBuffer {
 public:
  explicit OutBuffer(std::FILE* f) : f_(f), buf_(new char[capacity]) {}

  void put(char c) {
    if (used_ == capacity) drain();
    buf_[used_++] = c;
  }
  void write(const void* data, std::size_t n) {
    if (used_ + n > capacity) drain();
    if (n > capacity) {
      raw_write(data, n);
      return;
    }
    std::memcpy(buf_.get() + used_, data, n);
    used_ += n;
  }
  void write(std::string_view s) { write(s.data(), s.size()); }
  void flush() { drain(); }

 private:
  static constexpr std::size_t capacity = std::size_t{1} << 20;

  void drain() {
    raw_write(buf_.get(), used_);
    used_ = 0;
  }
  void raw_write(const void* data, std::size_t n) {
    if (n > 0 && std::fwrite(data, 1, n, f_) != n) throw std::system_error(errno, std::generic_category(), "write");
  }

  std::FILE* f_;
  std::unique_ptr<char[]> buf_;
  std::size_t used_ = 0;
};

// How a container is laid out in JSON: one entry per line (the big arrays, the top level)
// or all on one line. CBOR ignores it.
enum class Layout { lines, inline_ };

class JsonWriter {
 public:
  explicit JsonWriter(OutBuffer& out) : out_(out) {}

  void begin_object(std::size_t, Layout layout) { open('{', layout); }
  void end_object() { close('}'); }
  void begin_array(std::size_t, Layout layout) { open('[', layout); }
  void end_array() { close(']'); }

  void key(std::string_view k) {  // the format's own keys: plain ASCII, nothing to escape
    separate();
    out_.put('"');
    out_.write(k);
    out_.write("\": ", 3);
    after_key_ = true;
  }
  void number(double x) {
    separate();
    char buf[32];
    char* end = std::to_chars(buf, buf + sizeof buf, x).ptr;
    if (std::find_if(buf, end, [](char c) { return c == '.' || c == 'e'; }) == end) {
      *end++ = '.';
      *end++ = '0';
    }
    out_.write(buf, static_cast<std::size_t>(end - buf));
  }
  void index(Index k) {
    separate();
    char buf[24];
    char* end = std::to_chars(buf, buf + sizeof buf, k).ptr;
    out_.write(buf, static_cast<std::size_t>(end - buf));
  }
  void text(std::string_view s) {
    separate();
    out_.write(json(s).dump());  // nlohmann's escaping; rejects invalid UTF-8
  }
  void value(const json& j) {
    separate();
    out_.write(j.dump());
  }

 private:
  struct Open {
    Layout layout;
    bool empty = true;
  };

  // Before each value or key: the comma and line break that separate it from the last one.
  void separate() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (stack_.empty()) return;
    Open& open = stack_.back();
    if (!open.empty) out_.put(',');
    if (open.layout == Layout::lines) {
      newline(stack_.size());
    } else if (!open.empty) {
      out_.put(' ');
    }
    open.empty = false;
  }
  void open(char bracket, Layout layout) {
    separate();
    out_.put(bracket);
    stack_.push_back({layout});
  }
  void close(char bracket) {
    const Open open = stack_.back();
    stack_.pop_back();
    if (open.layout == Layout::lines && !open.empty) newline(stack_.size());
    out_.put(bracket);
  }
  void newline(std::size_t depth) {
    out_.put('\n');
    for (std::size_t k = 0; k < depth; ++k) out_.write("  ", 2);
  }

  OutBuffer& out_;
  std::vector<Open> stack_;
  bool after_key_ = false;
};

class CborWriter {
 public:
  explicit CborWriter(OutBuffer& out) : out_(out) {}

  void begin_object(std::size_t n, Layout) { head(5, n); }
  void end_object() {}
  void begin_array(std::size_t n, Layout) { head(4, n); }
  void end_array() {}
  void key(std::string_view k) { text(k); }

  void number(double x) {
    // float32 when exact (the cast is defined only within float's range).
    if (std::abs(x) <= std::numeric_limits<float>::max()) {
      const auto f = static_cast<float>(x);
      if (std::bit_cast<std::uint64_t>(static_cast<double>(f)) == std::bit_cast<std::uint64_t>(x)) {
        out_.put(static_cast<char>(0xfa));
        big_endian(std::bit_cast<std::uint32_t>(f), 4);
        return;
      }
    }
    out_.put(static_cast<char>(0xfb));
    big_endian(std::bit_cast<std::uint64_t>(x), 8);
  }
  void index(Index k) {
    if (k >= 0) head(0, static_cast<std::uint64_t>(k));
    else head(1, static_cast<std::uint64_t>(-(k + 1)));
  }
  void text(std::string_view s) {
    head(3, s.size());
    out_.write(s);
  }
  void value(const json& j) {
    const auto bytes = json::to_cbor(j);
    out_.write(bytes.data(), bytes.size());
  }

 private:
  // A CBOR data item head: major type and argument in the shortest form (RFC 8949, 3.1).
  void head(int major, std::uint64_t v) {
    const int m = major << 5;
    if (v < 24) {
      out_.put(static_cast<char>(m | static_cast<int>(v)));
    } else if (v <= 0xff) {
      out_.put(static_cast<char>(m | 24));
      big_endian(v, 1);
    } else if (v <= 0xffff) {
      out_.put(static_cast<char>(m | 25));
      big_endian(v, 2);
    } else if (v <= 0xffffffff) {
      out_.put(static_cast<char>(m | 26));
      big_endian(v, 4);
    } else {
      out_.put(static_cast<char>(m | 27));
      big_endian(v, 8);
    }
  }
  void big_endian(std::uint64_t v, int bytes) {
    char buf[8];
    for (int k = 0; k < bytes; ++k) buf[k] = static_cast<char>(v >> (8 * (bytes - 1 - k)));
    out_.write(buf, static_cast<std::size_t>(bytes));
  }

  OutBuffer& out_;
};

// The file's structure, once for both encodings.
template <class Writer>
void emit(Writer& w, const Network& net) {
  const bool has_config = !net.source.config.empty();
  // "beams" is optional and written only when there are any, so that a network without
  // bending gives the same bytes as before the field existed (and any version-1 reader).
  const bool has_beams = !net.beams.empty();
  w.begin_object(has_beams ? 12 : 11, Layout::lines);
  w.key("format");
  w.text(network_format_name);
  w.key("version");
  w.index(network_format_version);
  w.key("units");
  w.text("SI");

  w.key("source");
  w.begin_object(has_config ? 4 : 3, Layout::inline_);
  w.key("mesh");
  w.text(net.source.mesh);
  w.key("sha256");
  w.text(net.source.sha256);
  w.key("generator");
  w.text(net.source.generator);
  if (has_config) {
    w.key("config");
    w.value(json::parse(net.source.config));
  }
  w.end_object();

  w.key("materials");
  w.begin_array(net.materials.size(), Layout::lines);
  for (const Material& m : net.materials) {
    w.begin_object(3, Layout::inline_);
    w.key("name");
    w.text(m.name);
    w.key("E");
    w.number(m.E);
    w.key("thickness");
    w.number(m.thickness);
    w.end_object();
  }
  w.end_array();

  w.key("regions");
  w.begin_array(net.regions.size(), Layout::lines);
  for (const Region& r : net.regions) {
    w.begin_object(2, Layout::inline_);
    w.key("name");
    w.text(r.name);
    w.key("material");
    w.index(r.material);
    w.end_object();
  }
  w.end_array();

  w.key("points");
  w.begin_array(static_cast<std::size_t>(net.points.cols()), Layout::lines);
  for (Eigen::Index k = 0; k < net.points.cols(); ++k) {
    w.begin_array(3, Layout::inline_);
    for (int d = 0; d < 3; ++d) w.number(net.points(d, k));
    w.end_array();
  }
  w.end_array();

  w.key("segments");
  w.begin_array(net.segments.size(), Layout::lines);
  for (const Segment& s : net.segments) {
    w.begin_array(4, Layout::inline_);
    w.index(s.i);
    w.index(s.j);
    w.number(s.stiffness);
    w.number(s.rest_length);
    w.end_array();
  }
  w.end_array();

  w.key("elements");
  w.begin_array(net.elements.size(), Layout::lines);
  for (const Element& e : net.elements) {
    w.begin_object(4, Layout::inline_);
    w.key("region");
    w.index(e.region);
    w.key("points");
    w.begin_array(5, Layout::inline_);
    for (const Index p : e.points) w.index(p);
    w.end_array();
    w.key("area");
    w.number(e.area);
    w.key("recon");
    w.begin_array(3, Layout::inline_);
    for (int d = 0; d < 3; ++d) w.number(e.recon[d]);
    w.end_array();
    w.end_object();
  }
  w.end_array();

  w.key("chords");
  w.begin_array(net.chords.size(), Layout::lines);
  for (const Chord& c : net.chords) {
    w.begin_object(5, Layout::inline_);
    w.key("name");
    w.text(c.name);
    w.key("E");
    w.number(c.E);
    w.key("area");
    w.number(c.area);
    w.key("points");
    w.begin_array(c.points.size(), Layout::inline_);
    for (const Index p : c.points) w.index(p);
    w.end_array();
    w.key("segments");
    w.begin_array(c.segments.size(), Layout::inline_);
    for (const Index s : c.segments) w.index(s);
    w.end_array();
    w.end_object();
  }
  w.end_array();

  w.key("tethers");
  w.begin_array(net.tethers.size(), Layout::lines);
  for (const Tether& t : net.tethers) {
    w.begin_array(5, Layout::inline_);
    w.index(t.point);
    for (int d = 0; d < 3; ++d) w.number(t.anchor[d]);
    w.number(t.stiffness);
    w.end_array();
  }
  w.end_array();

  if (has_beams) {
    w.key("beams");
    w.begin_array(net.beams.size(), Layout::lines);
    for (const Beam& b : net.beams) {
      w.begin_array(8, Layout::inline_);
      w.index(b.i);
      w.index(b.k);
      w.index(b.j);
      w.index(b.frame);
      w.number(b.stiffness);
      for (int d = 0; d < 3; ++d) w.number(b.rest_curvature[d]);
      w.end_array();
    }
    w.end_array();
  }
  w.end_object();
}

}  // namespace

void emit_network(std::FILE* out, const Network& network, NetworkEncoding encoding) {
  OutBuffer buffer(out);
  if (encoding == NetworkEncoding::json) {
    JsonWriter w(buffer);
    emit(w, network);
    buffer.put('\n');
  } else {
    CborWriter w(buffer);
    emit(w, network);
  }
  buffer.flush();
}

}  // namespace fg
