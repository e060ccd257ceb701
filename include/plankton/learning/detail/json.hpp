// SPDX-License-Identifier: MIT
/// @file learning/detail/json.hpp
/// A minimal JSON reader (RFC 8259 values: objects, arrays, numbers, strings, true/false/null) for the
/// learning module's small files (environments, dataset indexes), so the module needs only Eigen.
/// Errors are `plankton::InputError` with id `plankton.learning.json.syntax` and line/column.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <plankton/core/error.hpp>

namespace plankton::learning::detail {

/// One parsed JSON value.
struct JsonValue {
  /// Kind of value.
  enum class Type { null, boolean, number, string, array, object };
  Type type = Type::null;                               ///< kind
  bool boolean = false;                                 ///< value when boolean
  double number = 0.0;                                  ///< value when number
  std::string string;                                   ///< value when string
  std::vector<JsonValue> array;                         ///< elements when array
  std::vector<std::pair<std::string, JsonValue>> object;  ///< members (in file order) when object
  int line = 0;                                         ///< 1-based line where the value starts
  int column = 0;                                       ///< 1-based column where the value starts

  /// Member `key` or null when absent (objects only).
  [[nodiscard]] const JsonValue* find(const std::string& key) const noexcept {
    for (const auto& [k, v] : object)
      if (k == key) return &v;
    return nullptr;
  }
};

/// Recursive-descent JSON parser over a string.
class JsonParser {
 public:
  /// Parse `text`; `file` names it in errors.
  JsonParser(std::string text, std::string file) : s_(std::move(text)), file_(std::move(file)) {}

  /// Parse one value followed only by whitespace.
  /// @throws InputError `plankton.learning.json.syntax`.
  JsonValue parse() {
    JsonValue v = value(0);
    skip_ws();
    if (i_ != s_.size()) fail("unexpected trailing characters");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& msg) const {
    plankton::detail::throw_input_error("plankton.learning.json.syntax", {file_, line_, col_, ""}, msg);
  }
  void advance() {
    if (s_[i_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++i_;
  }
  void skip_ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) advance();
  }
  void expect(char c) {
    skip_ws();
    if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
    advance();
  }
  bool literal(const char* word) {
    std::size_t n = std::char_traits<char>::length(word);
    if (s_.compare(i_, n, word) != 0) return false;
    for (std::size_t k = 0; k < n; ++k) advance();
    return true;
  }
  std::string str() {
    expect('"');
    std::string out;
    while (true) {
      if (i_ >= s_.size()) fail("unterminated string");
      const char c = s_[i_];
      if (c == '"') {
        advance();
        return out;
      }
      if (c == '\\') {
        advance();
        if (i_ >= s_.size()) fail("unterminated escape");
        const char e = s_[i_];
        switch (e) {
          case '"': out += '"'; break;
          case '\\': out += '\\'; break;
          case '/': out += '/'; break;
          case 'b': out += '\b'; break;
          case 'f': out += '\f'; break;
          case 'n': out += '\n'; break;
          case 'r': out += '\r'; break;
          case 't': out += '\t'; break;
          case 'u': {
            if (i_ + 4 >= s_.size()) fail("bad \\u escape");
            const unsigned long cp = std::strtoul(s_.substr(i_ + 1, 4).c_str(), nullptr, 16);
            for (int k = 0; k < 4; ++k) advance();
            if (cp < 0x80) {
              out += static_cast<char>(cp);
            } else if (cp < 0x800) {
              out += static_cast<char>(0xC0 | (cp >> 6));
              out += static_cast<char>(0x80 | (cp & 0x3F));
            } else {
              out += static_cast<char>(0xE0 | (cp >> 12));
              out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
              out += static_cast<char>(0x80 | (cp & 0x3F));
            }
            break;
          }
          default: fail(std::string("bad escape '\\") + e + "'");
        }
        advance();
        continue;
      }
      out += c;
      advance();
    }
  }
  JsonValue value(int depth) {
    if (depth > 64) fail("nesting too deep");
    skip_ws();
    if (i_ >= s_.size()) fail("unexpected end of input");
    JsonValue v;
    v.line = line_;
    v.column = col_;
    const char c = s_[i_];
    if (c == '{') {
      v.type = JsonValue::Type::object;
      advance();
      skip_ws();
      if (i_ < s_.size() && s_[i_] == '}') {
        advance();
        return v;
      }
      while (true) {
        skip_ws();
        std::string key = str();
        expect(':');
        v.object.emplace_back(std::move(key), value(depth + 1));
        skip_ws();
        if (i_ < s_.size() && s_[i_] == ',') {
          advance();
          continue;
        }
        expect('}');
        return v;
      }
    }
    if (c == '[') {
      v.type = JsonValue::Type::array;
      advance();
      skip_ws();
      if (i_ < s_.size() && s_[i_] == ']') {
        advance();
        return v;
      }
      while (true) {
        v.array.push_back(value(depth + 1));
        skip_ws();
        if (i_ < s_.size() && s_[i_] == ',') {
          advance();
          continue;
        }
        expect(']');
        return v;
      }
    }
    if (c == '"') {
      v.type = JsonValue::Type::string;
      v.string = str();
      return v;
    }
    if (literal("true")) {
      v.type = JsonValue::Type::boolean;
      v.boolean = true;
      return v;
    }
    if (literal("false")) {
      v.type = JsonValue::Type::boolean;
      return v;
    }
    if (literal("null")) return v;
    if (c == '-' || (c >= '0' && c <= '9')) {
      const char* begin = s_.c_str() + i_;
      char* end = nullptr;
      v.type = JsonValue::Type::number;
      v.number = std::strtod(begin, &end);
      if (end == begin) fail("bad number");
      const auto n = static_cast<std::size_t>(end - begin);
      for (std::size_t k = 0; k < n; ++k) advance();
      return v;
    }
    fail(std::string("unexpected character '") + c + "'");
  }

  std::string s_;
  std::string file_;
  std::size_t i_ = 0;
  int line_ = 1, col_ = 1;
};

/// Parse JSON text (`file` names it in error messages).
[[nodiscard]] inline JsonValue parse_json(std::string text, std::string file) {
  return JsonParser(std::move(text), std::move(file)).parse();
}

/// JSON string literal of `s` (quotes and escapes).
[[nodiscard]] inline std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

/// Shortest round-tripping decimal form of `x` (17 significant digits, trailing zeros trimmed).
[[nodiscard]] inline std::string json_number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  // prefer a shorter form when it round-trips
  for (int prec = 6; prec < 17; ++prec) {
    char b2[40];
    std::snprintf(b2, sizeof b2, "%.*g", prec, x);
    if (std::strtod(b2, nullptr) == x) return b2;
  }
  return buf;
}

}  // namespace plankton::learning::detail
