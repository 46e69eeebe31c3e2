#include "scenario/scenario_json.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "scenario/generator.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

TEST(ScenarioJson, RoundTripIsExact) {
  const ScenarioGenerator gen(load_scenario_spec(test::source_path("scenarios/bay_complex.yaml")));
  const Scenario sc = gen.generate(21);
  const std::string text = scenario_to_json(sc);
  const Scenario back = scenario_from_json(text, "s.json");
  EXPECT_EQ(scenario_to_json(back), text);
  EXPECT_EQ(back.start, sc.start);  // doubles survive bit for bit
  EXPECT_EQ(back.statics.size(), sc.statics.size());
}

TEST(ScenarioJson, BadInputIsInputError) {
  EXPECT_THROW(scenario_from_json("{\"format\": ", "s.json"), InputError);
  try {
    scenario_from_json(R"({"format": "parkrl.scenario.v1"})", "s.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("s.json: bad scenario: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace parkrl
