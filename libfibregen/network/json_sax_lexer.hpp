#pragma once
// Private to the network reader: a strict JSON (RFC 8259) lexer that reads a ChunkedFile and
// calls a handler with nlohmann's SAX events (start_object, key, number_float, ...).
//
// Why our own lexer instead of nlohmann::json::sax_parse: on a 276 MB network file (1e6
// points, 2e6 segments) nlohmann's lexer alone, with a handler that does nothing, takes
// 2.6 s: it pulls every character through its input adapter, copies every number into a
// token buffer and converts it with strtod. This one scans numbers and strings in place in
// the 1 MiB chunk and converts with std::from_chars (correctly rounded, so doubles still
// round-trip exactly): docs/benchmarks.md, "Network file I/O", has the figures. CBOR still
// goes through nlohmann, whose binary reader is already near the floor.
//
// It is iterative (a stack of open containers, no recursion), so nesting depth is bounded
// only by the handler, which refuses deep files itself. Events and their order are the same
// as nlohmann's for every valid document (tests/libfibregen/network/test_json_sax_lexer.cpp
// compares the two on the same inputs): integers without fraction or exponent become
// number_unsigned (>= 0) or number_integer (< 0), or number_float when they overflow 64 bits;
// container sizes are unknown (SIZE_MAX). A syntax error calls
// handler.syntax_error(line, column, what), which must throw.

#include "network/chunked_file.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fg {

template <class Handler>
class JsonSaxLexer {
 public:
  JsonSaxLexer(ChunkedFile& input, Handler& handler) : input_(input), handler_(handler) {}

  // Reads one JSON document (and nothing after it but white space). False if the handler
  // asked to stop (returned false from an event); syntax errors go to handler.syntax_error.
  bool parse() {
    if (!value_then_rest()) return false;
    skip_white_space();
    if (peek() != eof) error("unexpected content after the end of the document");
    return true;
  }

 private:
  static constexpr int eof = -1;
  static constexpr std::size_t unknown_size = std::numeric_limits<std::size_t>::max();

  // ---- input: a cursor in the current chunk ----
  int peek() {
    if (p_ == end_ && !refill()) return eof;
    return static_cast<unsigned char>(*p_);
  }
  void advance() { ++p_; }
  [[gnu::noinline]] bool refill() {
    consumed_ += static_cast<std::uint64_t>(end_ - chunk_);
    const std::span<const char> next = input_.read_chunk();
    chunk_ = p_ = next.data();
    end_ = p_ + next.size();
    return !next.empty();
  }
  std::uint64_t offset() const { return consumed_ + static_cast<std::uint64_t>(p_ - chunk_); }

  [[noreturn]] void error(std::string_view what) {
    handler_.syntax_error(line_, offset() - line_start_ + 1, what);
    std::abort();  // not reached: syntax_error throws
  }

  void skip_white_space() {
    for (;;) {
      while (p_ != end_) {
        const char c = *p_;
        if (c == ' ' || c == '\t' || c == '\r') {
          ++p_;
        } else if (c == '\n') {
          ++p_;
          ++line_;
          line_start_ = offset();
        } else {
          return;
        }
      }
      if (!refill()) return;
    }
  }

  void expect(char c, std::string_view what) {
    skip_white_space();
    if (peek() != static_cast<unsigned char>(c)) error(what);
    advance();
  }

  // ---- the document: an explicit stack of open containers (true: array) ----
  bool value_then_rest() {
    for (;;) {
      // A value starts here.
      skip_white_space();
      const int c = peek();
      if (c == '{') {
        advance();
        if (!handler_.start_object(unknown_size)) return false;
        skip_white_space();
        if (peek() == '}') {
          advance();
          if (!handler_.end_object()) return false;
        } else {
          open_.push_back(false);
          if (!key()) return false;
          continue;
        }
      } else if (c == '[') {
        advance();
        if (!handler_.start_array(unknown_size)) return false;
        skip_white_space();
        if (peek() == ']') {
          advance();
          if (!handler_.end_array()) return false;
        } else {
          open_.push_back(true);
          continue;
        }
      } else if (!scalar(c)) {
        return false;
      }
      // After a value: close containers until one goes on with a ','.
      for (;;) {
        if (open_.empty()) return true;
        skip_white_space();
        const int d = peek();
        const bool in_array = open_.back();
        if (d == ',') {
          advance();
          if (!in_array && !key()) return false;
          break;
        }
        if (d == (in_array ? ']' : '}')) {
          advance();
          open_.pop_back();
          if (!(in_array ? handler_.end_array() : handler_.end_object())) return false;
          continue;
        }
        error(in_array ? "expected ',' or ']' after an array entry" : "expected ',' or '}' after an object member");
      }
    }
  }

  bool key() {
    skip_white_space();
    if (peek() != '"') error("expected a member name in double quotes");
    advance();
    read_string();
    if (!handler_.key(text_)) return false;
    expect(':', "expected ':' after a member name");
    return true;
  }

  bool scalar(int c) {
    switch (c) {
      case '"':
        advance();
        read_string();
        return handler_.string(text_);
      case 't': literal("true"); return handler_.boolean(true);
      case 'f': literal("false"); return handler_.boolean(false);
      case 'n': literal("null"); return handler_.null();
      case eof: error("unexpected end of input: expected a value");
      default:
        if (c == '-' || (c >= '0' && c <= '9')) return number();
        error("expected a value (an object, array, string, number, true, false or null)");
    }
  }

  void literal(std::string_view word) {
    for (const char w : word) {
      if (peek() != static_cast<unsigned char>(w)) error("expected true, false or null");
      advance();
    }
  }

  // ---- strings: raw runs copied at once, escapes decoded, UTF-8 checked ----
  void read_string() {
    text_.clear();
    for (;;) {
      const char* run = p_;
      while (p_ != end_) {
        const auto u = static_cast<unsigned char>(*p_);
        if (u == '"' || u == '\\' || u < 0x20 || u >= 0x80) break;
        ++p_;
      }
      text_.append(run, p_);
      const int c = peek();
      if (c == '"') {
        advance();
        return;
      }
      if (c == eof) error("unexpected end of input inside a string");
      if (c == '\\') {
        advance();
        escape();
      } else if (c < 0x20) {
        error("control character inside a string (must be escaped)");
      } else if (c >= 0x80) {
        utf8_sequence(c);
      }
    }
  }

  void escape() {
    const int c = peek();
    advance();
    switch (c) {
      case '"': text_ += '"'; return;
      case '\\': text_ += '\\'; return;
      case '/': text_ += '/'; return;
      case 'b': text_ += '\b'; return;
      case 'f': text_ += '\f'; return;
      case 'n': text_ += '\n'; return;
      case 'r': text_ += '\r'; return;
      case 't': text_ += '\t'; return;
      case 'u': break;
      default: error("invalid escape in a string");
    }
    std::uint32_t code = hex4();
    if (code >= 0xD800 && code <= 0xDBFF) {  // a high surrogate must be followed by a low one
      if (peek() != '\\') error("lone UTF-16 surrogate in a \\u escape");
      advance();
      if (peek() != 'u') error("lone UTF-16 surrogate in a \\u escape");
      advance();
      const std::uint32_t low = hex4();
      if (low < 0xDC00 || low > 0xDFFF) error("lone UTF-16 surrogate in a \\u escape");
      code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
    } else if (code >= 0xDC00 && code <= 0xDFFF) {
      error("lone UTF-16 surrogate in a \\u escape");
    }
    append_utf8(code);
  }

  std::uint32_t hex4() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) {
      const int c = peek();
      int digit;
      if (c >= '0' && c <= '9') digit = c - '0';
      else if (c >= 'a' && c <= 'f') digit = c - 'a' + 10;
      else if (c >= 'A' && c <= 'F') digit = c - 'A' + 10;
      else error("expected four hexadecimal digits after \\u");
      advance();
      v = v * 16 + static_cast<std::uint32_t>(digit);
    }
    return v;
  }

  void append_utf8(std::uint32_t code) {
    if (code < 0x80) {
      text_ += static_cast<char>(code);
    } else if (code < 0x800) {
      text_ += static_cast<char>(0xC0 | (code >> 6));
      text_ += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      text_ += static_cast<char>(0xE0 | (code >> 12));
      text_ += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      text_ += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      text_ += static_cast<char>(0xF0 | (code >> 18));
      text_ += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      text_ += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      text_ += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  // One multi-byte UTF-8 character starting with byte `lead` (RFC 3629: no overlong forms,
  // no surrogates, nothing above U+10FFFF), so that every string can be written out again.
  void utf8_sequence(int lead) {
    int extra;
    std::uint32_t code;
    if (lead >= 0xC2 && lead <= 0xDF) extra = 1, code = static_cast<std::uint32_t>(lead & 0x1F);
    else if (lead >= 0xE0 && lead <= 0xEF) extra = 2, code = static_cast<std::uint32_t>(lead & 0x0F);
    else if (lead >= 0xF0 && lead <= 0xF4) extra = 3, code = static_cast<std::uint32_t>(lead & 0x07);
    else error("invalid UTF-8 in a string");
    text_ += static_cast<char>(lead);
    advance();
    for (int k = 0; k < extra; ++k) {
      const int c = peek();
      if (c == eof || (c & 0xC0) != 0x80) error("invalid UTF-8 in a string");
      code = (code << 6) | static_cast<std::uint32_t>(c & 0x3F);
      text_ += static_cast<char>(c);
      advance();
    }
    const std::uint32_t smallest[] = {0, 0x80, 0x800, 0x10000};
    if (code < smallest[extra] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
      error("invalid UTF-8 in a string");
  }

  // ---- numbers: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)? ----
  bool number() {
    number_.clear();
    bool integral = true;
    auto take = [this] {
      number_ += static_cast<char>(peek());
      advance();
    };
    auto digits = [&](std::string_view where) {
      const int c = peek();
      if (c < '0' || c > '9') error(where);
      while (true) {
        // Copy the run of digits in this chunk at once (the common case).
        const char* run = p_;
        while (p_ != end_ && *p_ >= '0' && *p_ <= '9') ++p_;
        number_.append(run, p_);
        if (p_ != end_ || !refill()) return;
        const int d = peek();
        if (d < '0' || d > '9') return;
      }
    };
    if (peek() == '-') take();
    if (peek() == '0') {
      take();
    } else {
      digits("expected a digit in a number");
    }
    if (peek() == '.') {
      integral = false;
      take();
      digits("expected a digit after the decimal point");
    }
    if (const int c = peek(); c == 'e' || c == 'E') {
      integral = false;
      take();
      if (const int s = peek(); s == '+' || s == '-') take();
      digits("expected a digit in the exponent");
    }
    const char* first = number_.data();
    const char* last = first + number_.size();
    if (integral) {
      if (number_[0] == '-') {
        std::int64_t i = 0;
        if (std::from_chars(first, last, i).ec == std::errc{}) return handler_.number_integer(i);
      } else {
        std::uint64_t u = 0;
        if (std::from_chars(first, last, u).ec == std::errc{}) return handler_.number_unsigned(u);
      }
      // Beyond 64 bits: a double, as nlohmann does.
    }
    double d = 0.0;
    const auto r = std::from_chars(first, last, d);
    if (r.ec == std::errc::result_out_of_range) {
      // Underflow is a (signed) zero or a subnormal, as strtod gives; overflow is an error.
      d = std::strtod(number_.c_str(), nullptr);
      if (!std::isfinite(d)) error("number " + number_ + " is out of the range of a double");
    }
    return handler_.number_float(d, empty_);
  }

  ChunkedFile& input_;
  Handler& handler_;
  const char* chunk_ = nullptr;  // the current chunk [chunk_, end_), the cursor p_
  const char* p_ = nullptr;
  const char* end_ = nullptr;
  std::uint64_t consumed_ = 0;   // bytes of the chunks before this one
  std::uint64_t line_ = 1;       // for messages: line and the offset where it starts
  std::uint64_t line_start_ = 0;
  std::vector<bool> open_;       // the open containers, innermost last (true: array)
  std::string text_;             // the last string or key
  std::string number_;           // the last number's characters
  std::string empty_;            // number_float's "original text" argument (unused)
};

}  // namespace fg
