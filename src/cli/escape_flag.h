// `parkrl eval --escape KEY=VALUE,...`: the stall escape's settings
// (env/stall_escape.h) for one evaluation; `--stall-escape` alone takes
// the defaults.
#pragma once

#include <string>

#include "env/stall_escape.h"

namespace parkrl {

// `base` with the settings of `text` and the escape on (empty: base as it
// is). Throws InputError naming --escape, the key and the value for an
// unknown key, a malformed pair or a value out of bounds.
StallEscapeConfig parse_escape_flag(const std::string& text, StallEscapeConfig base);

// The keys it takes with their bounds, for the help text and errors.
std::string escape_flag_keys();

}  // namespace parkrl
