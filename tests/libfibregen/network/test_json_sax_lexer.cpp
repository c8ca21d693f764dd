// The network reader's own JSON lexer (network/json_sax_lexer.hpp) against nlohmann's SAX
// parser: for every valid document both give the same events with the same values (doubles
// compared bit for bit), including documents larger than one 1 MiB chunk so that numbers,
// strings and escapes straddle chunk boundaries; every invalid document is refused by both.
#include "network/json_sax_lexer.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace fg {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct SyntaxError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Records every event as a line of text; doubles by their bits.
struct Recorder {
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  std::vector<std::string> events;

  bool null() { return add("null"); }
  bool boolean(bool b) { return add(b ? "true" : "false"); }
  bool number_integer(number_integer_t i) { return add(fmt::format("int {}", i)); }
  bool number_unsigned(number_unsigned_t u) { return add(fmt::format("uint {}", u)); }
  bool number_float(number_float_t d, const string_t&) {
    return add(fmt::format("float {:016x} ({})", std::bit_cast<std::uint64_t>(d), d));
  }
  bool string(string_t& s) { return add("string " + s); }
  bool binary(binary_t&) { return add("binary"); }
  bool start_object(std::size_t n) { return add(fmt::format("{{ {}", n)); }
  bool start_array(std::size_t n) { return add(fmt::format("[ {}", n)); }
  bool end_object() { return add("}"); }
  bool end_array() { return add("]"); }
  bool key(string_t& k) { return add("key " + k); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    throw SyntaxError(e.what());
  }
  [[noreturn]] void syntax_error(std::uint64_t line, std::uint64_t column, std::string_view what) {
    throw SyntaxError(fmt::format("line {}, column {}: {}", line, column, what));
  }

 private:
  bool add(std::string e) {
    events.push_back(std::move(e));
    return true;
  }
};

class JsonSaxLexerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::temp_directory_path() /
            fmt::format("fg_json_lexer_{}.json", ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove(file_); }

  void write(const std::string& text) const { std::ofstream(file_, std::ios::binary) << text; }

  std::vector<std::string> ours(const std::string& text) const {
    write(text);
    ChunkedFile input(file_);
    Recorder r;
    EXPECT_TRUE(JsonSaxLexer(input, r).parse());
    return r.events;
  }
  std::vector<std::string> theirs(const std::string& text) const {
    Recorder r;
    json::sax_parse(text, &r, json::input_format_t::json, /*strict=*/true);
    return r.events;
  }
  // The message of our lexer's error, "" if it accepted the text.
  std::string our_error(const std::string& text) const {
    write(text);
    ChunkedFile input(file_);
    Recorder r;
    try {
      JsonSaxLexer(input, r).parse();
    } catch (const SyntaxError& e) {
      return e.what();
    }
    return "";
  }
  bool nlohmann_refuses(const std::string& text) const {
    try {
      theirs(text);
    } catch (const SyntaxError&) {
      return true;
    } catch (const json::exception&) {
      return true;
    }
    return false;
  }

  fs::path file_;
};

TEST_F(JsonSaxLexerTest, SameEventsAsNlohmannOnSmallDocuments) {
  const std::vector<std::string> docs = {
      R"({})", R"([])", R"(  [ ]  )", R"({"a": {}, "b": [[], {}]})", R"(0)", R"(-0)", R"(-0.0)",
      R"("")", R"(true)", R"([true, false, null])",
      R"([0, 1, -1, 9223372036854775807, -9223372036854775808, 18446744073709551615])",
      R"([18446744073709551616, -9223372036854775809, 123456789012345678901234567890])",
      R"([1.0, 1e0, 1E+2, 1e-2, -2.5e-3, 0.1, 0.30000000000000004, 1.7976931348623157e308])",
      R"([5e-324, 4.9e-324, 2.2250738585072011e-308, 1e-400, -1e-400, 0e10, 123.456e-7])",
      R"(["plain", "esc \" \\ \/ \b \f \n \r \t", "\u00e9\u4e2d\ud83d\ude00", "ünïcødé 中 😀"])",
      "{\"k\":\n  [1,\r\n\t2]\n}",
      R"({"format": "ibvalve-network", "version": 1, "points": [[0.001, -0.002, 3e-3]], "x": {"y": [null]}})",
  };
  for (const auto& d : docs) {
    SCOPED_TRACE(d);
    EXPECT_EQ(ours(d), theirs(d));
  }
}

TEST_F(JsonSaxLexerTest, SameEventsAcrossChunkBoundaries) {
  // About 3 MiB: numbers of every length, strings with escapes and multi-byte characters,
  // so that tokens of every kind are cut by the 1 MiB chunk boundaries somewhere.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-320, 300);
  std::string text = "{\"values\": [";
  int strings = 0;
  while (text.size() < (3u << 20)) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    text += fmt::format("{}, {}, {:.17g}, ", v, static_cast<std::int64_t>(rng()), v);
    if (rng() % 16 == 0) {
      text += fmt::format("\"s{} \\\"q\\\" \\u00e9 ü 中 \\ud83d\\ude00 {}\", ", strings++, rng());
    }
  }
  text += "0], \"end\": \"done\"}\n";
  const auto a = ours(text);
  const auto b = theirs(text);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.size(); ++k) differ += a[k] != b[k];
  std::printf("    %zu events over %.1f MiB (%d strings), %zu differ from nlohmann's\n", a.size(),
              static_cast<double>(text.size()) / (1 << 20), strings, differ);
  EXPECT_EQ(differ, 0u);
}

TEST_F(JsonSaxLexerTest, InvalidDocumentsAreRefusedByBoth) {
  const std::vector<std::string> bad = {
      "", "   ", "{", "[", "[1,]", "[1 2]", "{\"a\" 1}", "{\"a\": 1,}", "{a: 1}", "{\"a\": }", "[01]",
      "[1.]", "[.5]", "[-]", "[1e]", "[1e+]", "[+1]", "[NaN]", "[Infinity]", "[1e999]", "[-1e999]",
      "[tru]", "[nul]", "[True]", "\"abc", "\"a\tb\"", "\"\\x\"", "\"\\u12g4\"", "\"\\ud800\"",
      "\"\\udc00\"", "\"\\ud800\\u0041\"", "\"\xff\"", "\"\xc0\xaf\"", "\"\xe2\x82\"", "\"\xed\xa0\x80\"",
      "{} {}", "[] x", "[1]]", "{\"a\": 1}}",
  };
  for (const auto& d : bad) {
    SCOPED_TRACE(d);
    const std::string msg = our_error(d);
    std::printf("    %-20s -> %s\n", ("'" + d + "'").c_str(), msg.c_str());
    EXPECT_FALSE(msg.empty());
    EXPECT_NE(msg.find("line 1, column"), std::string::npos);
    EXPECT_TRUE(nlohmann_refuses(d));
  }
}

TEST_F(JsonSaxLexerTest, ErrorsGiveLineAndColumn) {
  EXPECT_EQ(our_error("{\n  \"a\": [1,\n        2,, 3]}"), "line 3, column 11: expected a value (an object, array, string, number, true, false or null)");
  EXPECT_EQ(our_error("[1] 2"), "line 1, column 5: unexpected content after the end of the document");
}

}  // namespace
}  // namespace fg
