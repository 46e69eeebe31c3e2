#include "xml_util.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "sumo/input_limits.h"

namespace parkrl::sumo_xml {

Document::Document(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file)) {
  line_starts_.push_back(0);
  for (size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
  const pugi::xml_parse_result result =
      doc_.load_buffer(text_.data(), text_.size(), pugi::parse_default | pugi::parse_declaration);
  if (!result) {
    const size_t offset = result.offset < 0 ? 0 : static_cast<size_t>(result.offset);
    const int line = static_cast<int>(std::upper_bound(line_starts_.begin(), line_starts_.end(), offset) -
                                      line_starts_.begin());
    throw_input_error(file_, line, std::string("malformed XML: ") + result.description());
  }
}

Document Document::from_file(const std::string& path) { return Document(read_text_file(path), path); }

int Document::line_of(const pugi::xml_node& node) const {
  const ptrdiff_t offset = node.offset_debug();
  if (offset < 0) return 0;
  return static_cast<int>(std::upper_bound(line_starts_.begin(), line_starts_.end(), static_cast<size_t>(offset)) -
                          line_starts_.begin());
}

void Document::fail(const pugi::xml_node& node, const std::string& what) const {
  throw_input_error(file_, line_of(node), std::string("<") + node.name() + ">: " + what);
}

namespace {

// Whether `text` is well-formed UTF-8 (RFC 3629: no overlong forms, no
// surrogates, at most U+10FFFF). pugixml hands bytes through as they are;
// ids written into JSON and SUMO files must be text.
bool valid_utf8(const std::string& text) {
  size_t i = 0;
  while (i < text.size()) {
    const auto b = static_cast<unsigned char>(text[i]);
    int more = 0;
    unsigned min = 0;
    unsigned cp = 0;
    if (b < 0x80) {
      ++i;
      continue;
    } else if ((b & 0xE0) == 0xC0) {
      more = 1, min = 0x80, cp = b & 0x1F;
    } else if ((b & 0xF0) == 0xE0) {
      more = 2, min = 0x800, cp = b & 0x0F;
    } else if ((b & 0xF8) == 0xF0) {
      more = 3, min = 0x10000, cp = b & 0x07;
    } else {
      return false;
    }
    if (i + more >= text.size()) return false;  // truncated sequence
    for (int k = 1; k <= more; ++k) {
      const auto c = static_cast<unsigned char>(text[i + k]);
      if ((c & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (c & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += more + 1;
  }
  return true;
}

}  // namespace

std::string Document::text_of(const pugi::xml_node& node, const pugi::xml_attribute& a) const {
  std::string v = a.value();
  if (!valid_utf8(v)) fail(node, std::string("attribute '") + a.name() + "' is not valid UTF-8 text");
  return v;
}

std::string Document::required(const pugi::xml_node& node, const char* attr) const {
  const pugi::xml_attribute a = node.attribute(attr);
  if (!a) fail(node, std::string("missing attribute '") + attr + "'");
  return text_of(node, a);
}

std::string Document::optional(const pugi::xml_node& node, const char* attr, const std::string& fallback) const {
  const pugi::xml_attribute a = node.attribute(attr);
  return a ? text_of(node, a) : fallback;
}

namespace {
bool parse_double(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}
}  // namespace

double Document::number(const pugi::xml_node& node, const char* attr, double fallback) const {
  const pugi::xml_attribute a = node.attribute(attr);
  if (!a) return fallback;
  double v = 0.0;
  if (!parse_double(a.value(), &v)) {
    fail(node, std::string("attribute '") + attr + "' must be a number, found '" + a.value() + "'");
  }
  if (std::abs(v) > sumo_limits::kMaxCoordinateM) {
    fail(node, std::string("attribute '") + attr + "' is " + a.value() + ", beyond the bound of " +
                   std::to_string(static_cast<long>(sumo_limits::kMaxCoordinateM)) + " (docs/input_limits.md)");
  }
  return v;
}

double Document::required_number(const pugi::xml_node& node, const char* attr) const {
  required(node, attr);
  return number(node, attr, 0.0);
}

int Document::integer(const pugi::xml_node& node, const char* attr, int fallback, int max) const {
  const pugi::xml_attribute a = node.attribute(attr);
  if (!a) return fallback;
  const std::string text = a.value();
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size()) {
    fail(node, std::string("attribute '") + attr + "' must be an integer, found '" + text + "'");
  }
  // errno: beyond long's range; the bound is checked before the cast.
  if (errno != 0 || v > max || v < -static_cast<long>(max)) {
    fail(node, std::string("attribute '") + attr + "' is " + text + ", beyond the bound of " + std::to_string(max) +
                   " (docs/input_limits.md)");
  }
  return static_cast<int>(v);
}

bool Document::boolean(const pugi::xml_node& node, const char* attr, bool fallback) const {
  const pugi::xml_attribute a = node.attribute(attr);
  if (!a) return fallback;
  const std::string v = a.value();
  // SUMO's boolean spellings (StringUtils::toBool).
  if (v == "1" || v == "true" || v == "True" || v == "TRUE" || v == "yes" || v == "on" || v == "x") return true;
  if (v == "0" || v == "false" || v == "False" || v == "FALSE" || v == "no" || v == "off" || v == "-") return false;
  fail(node, std::string("attribute '") + attr + "' must be a boolean, found '" + v + "'");
}

Polyline Document::shape(const pugi::xml_node& node, const char* attr) const {
  const std::string text = required(node, attr);
  Polyline line;
  std::istringstream in(text);
  std::string point;
  while (in >> point) {
    if (line.size() >= static_cast<size_t>(sumo_limits::kMaxShapePoints)) {
      fail(node, std::string("attribute '") + attr + "' has more than " + std::to_string(sumo_limits::kMaxShapePoints) +
                     " points (docs/input_limits.md)");
    }
    const size_t c1 = point.find(',');
    double x = 0.0, y = 0.0;
    const size_t c2 = c1 == std::string::npos ? std::string::npos : point.find(',', c1 + 1);
    if (c1 == std::string::npos || !parse_double(point.substr(0, c1), &x) ||
        !parse_double(point.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1), &y)) {
      fail(node, std::string("attribute '") + attr + "' has a bad point '" + point + "'");
    }
    if (std::abs(x) > sumo_limits::kMaxCoordinateM || std::abs(y) > sumo_limits::kMaxCoordinateM) {
      fail(node, std::string("attribute '") + attr + "' has the point '" + point + "' beyond the bound of " +
                     std::to_string(static_cast<long>(sumo_limits::kMaxCoordinateM)) + " m (docs/input_limits.md)");
    }
    line.emplace_back(x, y);
  }
  if (line.size() < 2 && std::string(node.name()) != "poly") {
    fail(node, std::string("attribute '") + attr + "' needs at least two points, found '" + text + "'");
  }
  return line;
}

void Document::check_attributes(const pugi::xml_node& node, std::initializer_list<const char*> allowed) const {
  for (const pugi::xml_attribute& a : node.attributes()) {
    const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* n) { return std::strcmp(n, a.name()) == 0; });
    if (!known) fail(node, std::string("unknown attribute '") + a.name() + "'");
  }
}

}  // namespace parkrl::sumo_xml
