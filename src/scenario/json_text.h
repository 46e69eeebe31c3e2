// The text of a parkrl JSON file parsed, or one clear InputError naming the
// file: "empty file" for nothing but whitespace, else "malformed JSON: ...".
// Include from .cpp files only (it pulls in nlohmann/json).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "core/error.h"

namespace parkrl {

inline nlohmann::ordered_json parse_json_text(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw_input_error(file, 0, "empty file");
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::parse_error& err) {
    throw_input_error(file, 0, std::string("malformed JSON: ") + err.what());
  }
}

}  // namespace parkrl
