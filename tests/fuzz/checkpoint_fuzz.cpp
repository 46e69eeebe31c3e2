// Checkpoints: a safetensors file parsed from memory (first byte even), or
// a checkpoint folder whose state.json is the input, beside valid weights
// (first byte odd).
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_input.h"
#include "trainer/io/checkpoint.h"

namespace {

namespace fs = std::filesystem;

// A run folder with a valid checkpoint, made once per process.
const fs::path& run_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("parkrl_fuzz_checkpoint_" + std::to_string(getpid()));
    fs::remove_all(d);
    const float w[4] = {1, 2, 3, 4};
    parkrl::save_checkpoint(d, {{"w", parkrl::Tensor::f32({2, 2}, w)}}, R"({"step": 1})");
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace parkrl;
  const std::string text = fuzz::rest(data, size);
  fuzz::expect_input_errors_only([&] {
    if (fuzz::choice(data, size, 2) == 0) {
      parse_safetensors(text, "fuzz.safetensors");
    } else {
      const fs::path state = parkrl::checkpoint_dir(run_dir()) / "state.json";
      std::ofstream(state, std::ios::binary | std::ios::trunc) << text;
      load_checkpoint(run_dir());
      load_rank_checkpoint(run_dir(), 1);
    }
  });
  return 0;
}
