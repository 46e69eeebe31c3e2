// The text of a parkrl JSON file parsed, or one clear InputError naming the
// file: "empty file" for nothing but whitespace, "malformed JSON" at the line
// and column of a syntax error, and numbers beyond a double's range.
// Include from .cpp files only (it pulls in nlohmann/json).
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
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

template <typename Json = nlohmann::ordered_json>
Json parse_json_text(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw_input_error(file, 0, "empty file");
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
