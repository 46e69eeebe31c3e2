// A flag of bounded numeric settings, "KEY=VALUE,KEY=VALUE" (`parkrl drive
// --tracker`, `--traffic`): each key names one setting with its bounds,
// and every refusal names the flag, the key and the value.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace parkrl {

struct NumberKey {
  const char* name;
  double lo;
  double hi;
  bool integer = false;  // a count or a 0/1 switch
};

// For each pair of `text` (empty: none), set(index into keys, value).
// Throws InputError for an unknown key, a malformed pair or a value out of
// its bounds (or not whole, for an integer key).
void parse_key_values(const std::string& flag, const std::string& text, const std::vector<NumberKey>& keys,
                      const std::function<void(size_t key, double value)>& set);

// "name [lo, hi], ...", for the help text and the errors.
std::string describe_keys(const std::vector<NumberKey>& keys);

}  // namespace parkrl
