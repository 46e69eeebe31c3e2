// The text of a parkrl JSON file parsed, or one clear InputError naming the
// file: "empty file" for nothing but whitespace, "malformed JSON" at the line
// and column of a syntax error, and numbers beyond a double's range.
// Include from .cpp files only (it pulls in nlohmann/json).
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>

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

}  // namespace parkrl
