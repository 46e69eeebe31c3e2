// The YAML readers: a scenario spec, a vehicle, or a sensor layout (by the
// first byte). The spec's lot is not loaded: that is the SUMO target's.
#include "fuzz_input.h"
#include "scenario/spec_yaml.h"
#include "scenario/vehicle_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace parkrl;
  const std::string text = fuzz::rest(data, size);
  fuzz::expect_input_errors_only([&] {
    switch (fuzz::choice(data, size, 3)) {
      case 0: parse_scenario_spec(text, "fuzz.yaml"); break;
      case 1: parse_vehicle_yaml(text, "fuzz.yaml"); break;
      default: parse_ray_layout_yaml(text, "fuzz.yaml"); break;
    }
  });
  return 0;
}
