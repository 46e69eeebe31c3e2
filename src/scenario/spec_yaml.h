// ScenarioSpec <-> YAML. Unknown keys and wrong types are InputErrors of the
// form "file:line: key 'a.b': what"; readers take text (tests need no file).
#pragma once

#include <string>

#include "scenario/spec.h"

namespace parkrl {

// `file` names the text in messages; relative lot paths resolve against its folder.
ScenarioSpec parse_scenario_spec(const std::string& yaml_text, const std::string& file);
ScenarioSpec load_scenario_spec(const std::string& path);
// The spec in `path` with `overrides_yaml` (a YAML or JSON mapping of spec
// keys, deep-merged as a curriculum lesson's `set:` is; empty: none) on top. The file's
// own errors name the file; an error the overrides bring in names
// `overrides_name` (line 0: the merged text's lines are no file's).
ScenarioSpec load_scenario_spec_with(const std::string& path, const std::string& overrides_yaml,
                                     const std::string& overrides_name);
// Writes every field, so the text reads back to an equal spec.
std::string scenario_spec_to_yaml(const ScenarioSpec& spec);

}  // namespace parkrl
