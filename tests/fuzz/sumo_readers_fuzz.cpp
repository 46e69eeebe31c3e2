// The SUMO readers: a .net.xml (first byte even) or an additional file placed
// on a fixed one-lane network (first byte odd).
#include "fuzz_input.h"
#include "sumo/readers.h"

namespace {

const char* kNet = R"(<net><edge id="e"><lane id="e_0" length="60" width="3.2" shape="0,-1.6 60,-1.6"/></edge></net>)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace parkrl;
  const std::string text = fuzz::rest(data, size);
  fuzz::expect_input_errors_only([&] {
    if (fuzz::choice(data, size, 2) == 0) {
      read_net_lanes(text, "fuzz.net.xml");
    } else {
      build_lot("fuzz", read_net_lanes(kNet, "fixed.net.xml"), read_additional(text, "fuzz.add.xml"), "fuzz.add.xml");
    }
  });
  return 0;
}
