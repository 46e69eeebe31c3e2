// Shared pieces of the SUMO XML readers: parse a document with line numbers,
// typed attribute access whose errors say file, line, element and value.
// Internal to src/sumo.
#pragma once

#include "core/text_file.h"

#include <pugixml.hpp>

#include <initializer_list>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace parkrl::sumo_xml {

class Document {
 public:
  // Parses text; `file` names it in messages. Throws InputError with the
  // line of a syntax error.
  Document(std::string text, std::string file);
  static Document from_file(const std::string& path);

  const pugi::xml_document& doc() const { return doc_; }
  const std::string& file() const { return file_; }
  int line_of(const pugi::xml_node& node) const;

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const;

  // Strings must be valid UTF-8.
  std::string required(const pugi::xml_node& node, const char* attr) const;
  std::string optional(const pugi::xml_node& node, const char* attr, const std::string& fallback) const;
  double number(const pugi::xml_node& node, const char* attr, double fallback) const;
  double required_number(const pugi::xml_node& node, const char* attr) const;
  // Numbers beyond sumo_limits::kMaxCoordinateM (input_limits.h) fail.
  // An integer beyond +-max fails before it is cast.
  int integer(const pugi::xml_node& node, const char* attr, int fallback, int max) const;
  bool boolean(const pugi::xml_node& node, const char* attr, bool fallback) const;
  Polyline shape(const pugi::xml_node& node, const char* attr) const;
  // Fails on any attribute not in `allowed`.
  void check_attributes(const pugi::xml_node& node, std::initializer_list<const char*> allowed) const;

 private:
  std::string text_of(const pugi::xml_node& node, const pugi::xml_attribute& a) const;

  std::string text_;
  std::string file_;
  pugi::xml_document doc_;
  std::vector<size_t> line_starts_;
};

using ::parkrl::read_text_file;  // core/text_file.h

}  // namespace parkrl::sumo_xml
