#include "cli/flag_checks.h"

#include <sstream>

#include "core/error.h"

namespace parkrl {

void require_flag_in(const std::string& flag, long long value, long long lo, long long hi) {
  if (value < lo || value > hi) {
    throw InputError(flag + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
                     std::to_string(value));
  }
}

void require_flag_within(const std::string& flag, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream text;
    text << flag << " must be in [" << lo << ", " << hi << "], found " << value;
    throw InputError(text.str());
  }
}

}  // namespace parkrl
