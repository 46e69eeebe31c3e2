// The training readers: a run file or a curriculum (by the first byte).
// Paths they name resolve against a folder that does not exist, so a run
// file's hyperparameters file and a curriculum's lessons end as the missing
// files they are; what is fuzzed is the reading of the text itself.
#include "fuzz_input.h"
#include "trainer/curriculum.h"
#include "trainer/train_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace parkrl;
  const std::string text = fuzz::rest(data, size);
  fuzz::expect_input_errors_only([&] {
    if (fuzz::choice(data, size, 2) == 0) {
      parse_train_config(text, "/nonexistent/fuzz.yaml");
    } else {
      parse_curriculum(text, "/nonexistent/fuzz.yaml");
    }
  });
  return 0;
}
