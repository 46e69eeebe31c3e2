// `parkrl eval --mask KEY=VALUE,...`: the action mask's numeric settings
// (env/action_mask.h) for one evaluation, so that a checkpoint can be
// measured under another margin or speed margin than it trained with
// without editing its run file. 0/1 keys switch a part on or off.
#pragma once

#include <string>

#include "env/env_config.h"

namespace parkrl {

// `base` with the settings of `text` and the mask on (empty: base as it
// is). Throws InputError naming --mask, the key and the value for an
// unknown key, a malformed pair or a value out of bounds.
ActionMaskConfig parse_mask_flag(const std::string& text, ActionMaskConfig base);

// The keys it takes with their bounds, for the help text and errors.
std::string mask_flag_keys();

}  // namespace parkrl
