#include "core/error.h"

namespace parkrl {

std::string located(const std::string& file, int line, const std::string& what) {
  if (line > 0) return file + ":" + std::to_string(line) + ": " + what;
  return file + ": " + what;
}

void throw_input_error(const std::string& file, int line, const std::string& what) {
  throw InputError(located(file, line, what));
}

}  // namespace parkrl
