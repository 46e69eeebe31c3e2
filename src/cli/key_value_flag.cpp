#include "cli/key_value_flag.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/error.h"
#include "scenario/yaml_reader.h"

namespace parkrl {

std::string describe_keys(const std::vector<NumberKey>& keys) {
  std::string out;
  for (const NumberKey& k : keys) {
    out += std::string(out.empty() ? "" : ", ") + k.name + " [" + yaml_number(k.lo) + ", " + yaml_number(k.hi) + "]";
  }
  return out;
}

void parse_key_values(const std::string& flag, const std::string& text, const std::vector<NumberKey>& keys,
                      const std::function<void(size_t key, double value)>& set) {
  std::istringstream pairs(text);
  std::string pair;
  while (std::getline(pairs, pair, ',')) {
    const size_t eq = pair.find('=');
    if (eq == std::string::npos) {
      throw InputError(flag + ": '" + pair + "' is not KEY=VALUE (keys: " + describe_keys(keys) + ")");
    }
    const std::string key = pair.substr(0, eq);
    const std::string value = pair.substr(eq + 1);
    size_t found = keys.size();
    for (size_t i = 0; i < keys.size(); ++i) {
      if (key == keys[i].name) found = i;
    }
    if (found == keys.size()) throw InputError(flag + ": unknown key '" + key + "' (keys: " + describe_keys(keys) + ")");
    const NumberKey& k = keys[found];
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !(v >= k.lo && v <= k.hi) || (k.integer && v != std::floor(v))) {
      throw InputError(flag + ": " + key + " must be " + (k.integer ? "a whole number" : "a number") + " in [" +
                       yaml_number(k.lo) + ", " + yaml_number(k.hi) + "], found '" + value + "'");
    }
    set(found, v);
  }
}

}  // namespace parkrl
