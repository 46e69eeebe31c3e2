// The JSON readers of generated files: a scenario or an episode (by the
// first byte).
#include "fuzz_input.h"
#include "scenario/episode_json.h"
#include "scenario/scenario_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace parkrl;
  const std::string text = fuzz::rest(data, size);
  fuzz::expect_input_errors_only([&] {
    if (fuzz::choice(data, size, 2) == 0) {
      scenario_from_json(text, "fuzz.json");
    } else {
      episode_from_json(text, "fuzz.json");
    }
  });
  return 0;
}
