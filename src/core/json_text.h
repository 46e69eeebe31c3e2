// The text of a parkrl JSON file parsed, or one clear InputError naming the
// file: "empty file" for nothing but whitespace, "malformed JSON" at the line
// and column of a syntax error, and numbers beyond a double's range; a
// missing key or a wrong type found while reading the parsed value, at the
// line of the value (throw_json_error). Include from .cpp files only (it
// pulls in nlohmann/json).
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <iterator>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "core/error.h"

namespace parkrl {

struct TextPosition {
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in bytes
};

// The line and column of byte `offset` (0-based) of `text`.
inline TextPosition position_of(const std::string& text, size_t offset) {
  offset = std::min(offset, text.size());
  const auto begin = text.begin();
  const auto at = begin + static_cast<std::ptrdiff_t>(offset);
  const int line = 1 + static_cast<int>(std::count(begin, at, '\n'));
  const size_t line_start = offset == 0 ? 0 : text.rfind('\n', offset - 1);
  const int column = static_cast<int>(line_start == std::string::npos || offset == 0 ? offset + 1 : offset - line_start);
  return {line, column};
}

// nlohmann keeps no positions in a parsed value, so the position of a value
// is found again in the text: a SAX pass reads it through an iterator that
// counts the bytes the lexer has taken.
namespace json_position {

struct CountingIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* at = nullptr;
  size_t* taken = nullptr;  // bytes before the one read last
  const char* begin = nullptr;
  reference operator*() const {
    *taken = static_cast<size_t>(at - begin);
    return *at;
  }
  CountingIterator& operator++() {
    ++at;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++at;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return at == o.at; }
  bool operator!=(const CountingIterator& o) const { return at != o.at; }
};

// Follows the JSON pointer of every value as the parser meets it and notes
// where the lexer was when the wanted one began.
class PointerFinder : public nlohmann::json_sax<nlohmann::json> {
 public:
  PointerFinder(std::string wanted, const size_t* taken)
      : wanted_(std::move(wanted)),
        wanted_depth_(static_cast<size_t>(std::count(wanted_.begin(), wanted_.end(), '/'))),
        taken_(taken) {}
  std::optional<size_t> found;

  bool null() override { return scalar(); }
  bool boolean(bool) override { return scalar(); }
  bool number_integer(number_integer_t) override { return scalar(); }
  bool number_unsigned(number_unsigned_t) override { return scalar(); }
  bool number_float(number_float_t, const string_t&) override { return scalar(); }
  bool string(string_t&) override { return scalar(); }
  bool binary(binary_t&) override { return scalar(); }
  bool start_object(std::size_t) override { return open(false); }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  struct Frame {
    bool array = false;
    size_t index = 0;
    std::string key;
  };
  void begin_value() {
    // Only values at the wanted depth can match: the work stays linear in the text.
    if (found || frames_.size() != wanted_depth_) return;
    std::string path;
    for (const Frame& f : frames_) {
      path += '/';
      if (f.array) {
        path += std::to_string(f.index);
      } else {
        for (char c : f.key) path += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
      }
    }
    if (path == wanted_) found = *taken_;
  }
  void end_value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  bool scalar() {
    begin_value();
    end_value();
    return !found;
  }
  bool open(bool array) {
    begin_value();
    frames_.push_back({array, 0, {}});
    return !found;
  }
  bool close() {
    frames_.pop_back();
    end_value();
    return true;
  }
  std::string wanted_;
  size_t wanted_depth_;
  const size_t* taken_;
  std::vector<Frame> frames_;
};

}  // namespace json_position

// Where the value at JSON pointer `pointer` ("/slots/3/box", "" for the
// whole document) stands in `text`; line 0 when the text has none there.
inline TextPosition position_of_pointer(const std::string& text, const std::string& pointer) {
  size_t taken = 0;
  json_position::PointerFinder finder(pointer, &taken);
  const json_position::CountingIterator first{text.data(), &taken, text.data()};
  const json_position::CountingIterator last{text.data() + text.size(), &taken, text.data()};
  nlohmann::json::sax_parse(first, last, &finder);
  if (!finder.found) return {};
  return position_of(text, *finder.found);
}

// An exception nlohmann threw while a parsed value of `text` was read, as
// one located InputError: "file:line: context: /a/0/b: what". The pointer is
// in the message because the project builds with JSON_DIAGNOSTICS
// (CMakeLists.txt); without one the line is 0.
[[noreturn]] inline void throw_json_error(const std::string& file, const std::string& text, const std::string& context,
                                          const nlohmann::json::exception& e) {
  std::string what = e.what();
  const size_t tag_end = what.find("] ");
  if (tag_end != std::string::npos) what = what.substr(tag_end + 2);  // drop "[json.exception.type_error.302]"
  int line = 0;
  if (what.rfind("(", 0) == 0 && what.find(") ") != std::string::npos) {
    const std::string pointer = what.substr(1, what.find(") ") - 1);
    line = position_of_pointer(text, pointer).line;
    what = (pointer.empty() ? std::string("/") : pointer) + ": " + what.substr(what.find(") ") + 2);
  }
  throw_input_error(file, line, context + ": " + what);
}

// A value that parsed but is wrong where it stands, thrown as nlohmann
// throws its own type errors: with JSON_DIAGNOSTICS the message starts with
// the value's pointer, so the caller's throw_json_error names its line. Only
// inside a try block that ends in throw_json_error.
template <typename Json>
[[noreturn]] void throw_json_value_error(const Json& value, const std::string& what) {
  throw nlohmann::detail::other_error::create(501, what, &value);
}

// parkrl's JSON files nest 6 levels at most. Deeper input is refused before
// nlohmann sees it: copying a parsed value recurses once per level, so a
// hostile file of nested brackets would overflow the stack.
inline constexpr int kMaxJsonDepth = 64;

// The first byte where brackets outside strings nest deeper than `max_depth`.
inline std::optional<size_t> too_deep_at(const std::string& text, int max_depth) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::nullopt;
}

template <typename Json = nlohmann::ordered_json>
Json parse_json_text(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw_input_error(file, 0, "empty file");
  if (const std::optional<size_t> at = too_deep_at(text, kMaxJsonDepth)) {
    const TextPosition p = position_of(text, *at);
    throw_input_error(file, p.line, "column " + std::to_string(p.column) + ": nested deeper than " +
                                        std::to_string(kMaxJsonDepth) + " levels");
  }
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::parse_error& err) {
    // nlohmann's byte is 1-based: the character where reading stopped.
    const TextPosition p = position_of(text, err.byte == 0 ? 0 : err.byte - 1);
    throw_input_error(file, p.line, "column " + std::to_string(p.column) + ": malformed JSON: " + err.what());
  } catch (const nlohmann::json::exception& err) {
    // out_of_range 406: a number beyond a double (a 400-digit integer).
    throw_input_error(file, 0, std::string("bad JSON: ") + err.what());
  }
}

// A JSON value as an integer of type T, or nothing when it is not an
// integer that fits T. nlohmann's get<T>() converts a float, or an integer
// beyond T, with undefined behaviour.
template <typename T, typename Json>
std::optional<T> checked_integer(const Json& v) {
  if (v.is_number_unsigned()) {
    const uint64_t u = v.template get<uint64_t>();
    if (std::in_range<T>(u)) return static_cast<T>(u);
  } else if (v.is_number_integer()) {
    const int64_t i = v.template get<int64_t>();
    if (std::in_range<T>(i)) return static_cast<T>(i);
  }
  return std::nullopt;
}

// j[key] as an integer of type T; anything else is bad input that names the
// key. A missing key throws nlohmann's out_of_range, as at() does.
template <typename T, typename Json>
T integer_at(const Json& j, const char* key, const std::string& file) {
  const Json& v = j.at(key);
  if (const std::optional<T> x = checked_integer<T>(v)) return *x;
  throw_input_error(file, 0,
                    std::string("'") + key + "' must be an integer in [" + std::to_string(std::numeric_limits<T>::min()) +
                        ", " + std::to_string(std::numeric_limits<T>::max()) + "], found " +
                        (v.is_number() ? v.dump() : std::string("a ") + v.type_name()));
}

// An unsigned 64-bit number written as a JSON string (RNG states: JSON
// numbers are doubles to many readers). Anything else is bad input naming
// `what` and the value.
template <typename Json>
uint64_t u64_from_string(const Json& w, const std::string& file, const std::string& what) {
  const std::string text = w.is_string() ? w.template get<std::string>() : std::string();
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (!w.is_string() || text.empty() || ec != std::errc() || end != text.data() + text.size()) {
    throw_input_error(file, 0, what + ": expected unsigned 64-bit numbers as strings, found " + w.dump());
  }
  return v;
}

}  // namespace parkrl
