// Shared by the libFuzzer targets (tools/fuzz.sh): the contract under test
// is the README's: bad input ends as an InputError (exit status 2), never as
// another exception, a crash, a sanitizer report or unbounded work. An
// InputError is the expected outcome; anything else escapes to libFuzzer,
// which reports it and saves the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"

namespace parkrl::fuzz {

// The first byte chooses among `choices` readers; the rest is the input.
inline int choice(const uint8_t* data, size_t size, int choices) { return size == 0 ? 0 : data[0] % choices; }
inline std::string rest(const uint8_t* data, size_t size) {
  return size == 0 ? std::string() : std::string(reinterpret_cast<const char*>(data) + 1, size - 1);
}

template <typename F>
void expect_input_errors_only(F&& f) {
  try {
    f();
  } catch (const InputError&) {
    // bad input, reported as such: fine
  }
}

}  // namespace parkrl::fuzz
