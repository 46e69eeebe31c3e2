// The error types of parkrl (docs/architecture.md, three kinds of failure):
// bad user input is an InputError (exit status 2) whose message names the
// file, line and value; anything else is an internal failure (exit status 1).
#pragma once

#include <stdexcept>
#include <string>

namespace parkrl {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "file:line: what" (ninja's form); line 0 means "no line", giving "file: what".
std::string located(const std::string& file, int line, const std::string& what);

[[noreturn]] void throw_input_error(const std::string& file, int line, const std::string& what);

// `what` without located()'s "file:line: " (or "file: ") prefix for `file`,
// for an error found in text that is not that file's (a merged or embedded
// copy), so that it can be located again where the text came from.
std::string unlocated(const std::string& what, const std::string& file);

}  // namespace parkrl
