#include "core/error.h"

namespace parkrl {

std::string located(const std::string& file, int line, const std::string& what) {
  if (line > 0) return file + ":" + std::to_string(line) + ": " + what;
  return file + ": " + what;
}

std::string unlocated(const std::string& what, const std::string& file) {
  if (what.rfind(file + ":", 0) != 0) return what;
  const size_t after = what.find(": ", file.size());
  return after == std::string::npos ? what : what.substr(after + 2);
}

void throw_input_error(const std::string& file, int line, const std::string& what) {
  throw InputError(located(file, line, what));
}

}  // namespace parkrl
