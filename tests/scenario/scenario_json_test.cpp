#include "scenario/scenario_json.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "core/json_text.h"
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

// A wrong type or a missing key deep in a scenario: its JSON pointer, at its line.
TEST(ScenarioJson, WrongTypesAreLocatedByLineAndPointer) {
  const ScenarioGenerator gen(load_scenario_spec(test::source_path("scenarios/bay.yaml")));
  std::string text = scenario_to_json(gen.generate(3));
  const size_t at = text.find("\"occupied\": ", text.find("\"slots\""));
  const size_t value = at + std::string("\"occupied\": ").size();
  text.replace(value, text.find_first_of(",\n}", value) - value, "\"yes\"");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  EXPECT_EQ(test::message_of([&] { scenario_from_json(text, "s.json"); }),
            "s.json:" + std::to_string(line) + ": bad scenario: /slots/0/occupied: type must be boolean, but is string");
  // The position of any pointer, and none for a pointer the text lacks.
  EXPECT_EQ(position_of_pointer("{\n \"a\": [1,\n 2]}", "/a/1").line, 3);
  EXPECT_EQ(position_of_pointer("{\n \"a/b\": {\"c~\": 4}}", "/a~1b/c~0").line, 2);
  EXPECT_EQ(position_of_pointer("{\"a\": 1}", "/b").line, 0);
  // Nesting before the wrong value: values deeper than the pointer are not compared.
  const std::string nested = "{\"a\": " + std::string(60, '[') + std::string(60, ']') + ",\n\"format\": 5}";
  EXPECT_EQ(test::message_of([&] { scenario_from_json(nested, "d.json"); }),
            "d.json:2: bad scenario: /format: type must be string, but is number");
  // Hostile nesting is refused before parsing (copying a parsed value
  // recurses per level: 20,000 levels overflowed the stack under ASan).
  const std::string deep = "{\"a\": \"[[\",\n \"b\": " + std::string(20000, '[') + std::string(20000, ']') + "}";
  EXPECT_EQ(test::message_of([&] { scenario_from_json(deep, "d.json"); }),
            "d.json:2: column 70: nested deeper than 64 levels");
}

// A scenario with huge coordinates or numbers is bad input, not an image
// that OpenCV refuses to allocate later; nor is a box of no size one that
// ODE aborts on.
TEST(ScenarioJson, HugeNumbersAreBoundedInput) {
  const ScenarioGenerator gen(load_scenario_spec(test::source_path("scenarios/bay.yaml")));
  const std::string text = scenario_to_json(gen.generate(3));
  auto with_bounds_min_x = [&](const std::string& value) {
    std::string t = text;
    const size_t at = t.find("\"min_m\": [");
    const size_t open = t.find('[', at) + 1;
    const size_t comma = t.find(',', open);
    t.replace(open, comma - open, value);
    return t;
  };
  EXPECT_EQ(test::message_of([&] { scenario_from_json(with_bounds_min_x("-1e300"), "s.json"); }),
            "s.json: bad scenario: the number -1e+300 is beyond the bound of 100000 (docs/input_limits.md)");
  std::string flat = text;
  const size_t width = flat.find("\"width_m\": ", flat.find("\"statics\""));
  flat.replace(width, flat.find_first_of(",}", width) - width, "\"width_m\": 0");
  EXPECT_EQ(test::message_of([&] { scenario_from_json(flat, "s.json"); }).substr(0, 41),
            "s.json: bad scenario: a box of 60.0 x 0 m");
  EXPECT_NE(test::message_of([&] { scenario_from_json(with_bounds_min_x("-90000"), "s.json"); })
                .find("s.json: the bounds span 9"),
            std::string::npos);
  EXPECT_EQ(test::message_of([&] { scenario_from_json(with_bounds_min_x(std::string(400, '9')), "s.json"); }).substr(0, 60),
            "s.json: bad JSON: [json.exception.out_of_range.406] number o");
}

// Found by tools/fuzz.sh scenario_json: an integer field written as a float,
// or beyond its type (a seed past 2^64 parses as a double), is bad input;
// nlohmann's own conversion would be undefined behaviour.
TEST(ScenarioJson, IntegersOutOfTheirRangeAreBadInput) {
  const ScenarioGenerator gen(load_scenario_spec(test::source_path("scenarios/bay.yaml")));
  const std::string text = scenario_to_json(gen.generate(3));
  auto with_seed = [&](const std::string& value) {
    std::string t = text;
    const size_t at = t.find("\"seed\": ") + 8;
    t.replace(at, t.find_first_of(",\n", at) - at, value);
    return t;
  };
  EXPECT_EQ(test::message_of([&] { scenario_from_json(with_seed("18913414364902440083"), "s.json"); }),
            "s.json: 'seed' must be an integer in [0, 18446744073709551615], found 1.891341436490244e+19");
  EXPECT_EQ(test::message_of([&] { scenario_from_json(with_seed("-1"), "s.json"); }),
            "s.json: 'seed' must be an integer in [0, 18446744073709551615], found -1");
  EXPECT_EQ(test::message_of([&] { scenario_from_json(with_seed("\"3\""), "s.json"); }),
            "s.json: 'seed' must be an integer in [0, 18446744073709551615], found a string");
  EXPECT_NO_THROW(scenario_from_json(with_seed("18446744073709551615"), "s.json"));
}

}  // namespace
}  // namespace parkrl
