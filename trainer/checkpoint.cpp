#include "trainer/checkpoint.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "trainer/crc32c.h"

namespace parkrl {

namespace fs = std::filesystem;

fs::path checkpoint_dir(const fs::path& run_dir) { return run_dir / "checkpoint"; }

namespace {

void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path.string(), 0, "cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void save_checkpoint(const fs::path& run_dir, const TensorMap& tensors, const std::string& state_json) {
  const fs::path final_dir = checkpoint_dir(run_dir);
  const fs::path fresh = run_dir / "checkpoint.new";
  const fs::path old = run_dir / "checkpoint.old";
  fs::remove_all(fresh);
  fs::create_directories(fresh);
  const std::string weights = safetensors_bytes(tensors, {{"format", "parkrl.weights.v1"}});
  nlohmann::json state = nlohmann::json::parse(state_json);
  state["weights_file"] = "model.safetensors";
  state["weights_bytes"] = weights.size();
  state["weights_crc32c"] = crc32c(weights.data(), weights.size());
  write_file(fresh / "model.safetensors", weights);
  write_file(fresh / "state.json", state.dump(1) + "\n");
  // Swap: the old checkpoint stays until the new one is in place.
  fs::remove_all(old);
  if (fs::exists(final_dir)) fs::rename(final_dir, old);
  fs::rename(fresh, final_dir);
  fs::remove_all(old);
}

Checkpoint load_checkpoint(const fs::path& run_dir) {
  fs::path dir = checkpoint_dir(run_dir);
  // A crash between the two renames leaves only checkpoint.old: use it.
  if (!fs::exists(dir) && fs::exists(run_dir / "checkpoint.old")) dir = run_dir / "checkpoint.old";
  if (!fs::exists(dir / "state.json")) {
    throw_input_error(run_dir.string(), 0, "no checkpoint (expected " + (dir / "state.json").string() + ")");
  }
  const std::string state_path = (dir / "state.json").string();
  nlohmann::json state;
  try {
    state = nlohmann::json::parse(read_file(dir / "state.json"));
  } catch (const nlohmann::json::parse_error& e) {
    throw_input_error(state_path, 0, std::string("malformed JSON (truncated?): ") + e.what());
  }
  if (!state.is_object() || !state.contains("weights_bytes") || !state.contains("weights_crc32c")) {
    throw_input_error(state_path, 0, "not a parkrl checkpoint state (no weights_bytes / weights_crc32c)");
  }
  const fs::path weights_path = dir / "model.safetensors";
  const std::string weights = read_file(weights_path);
  if (weights.size() != state["weights_bytes"].get<uint64_t>()) {
    throw_input_error(weights_path.string(), 0, "has " + std::to_string(weights.size()) + " bytes, the checkpoint says " +
                                                    std::to_string(state["weights_bytes"].get<uint64_t>()) + " (truncated?)");
  }
  if (crc32c(weights.data(), weights.size()) != state["weights_crc32c"].get<uint32_t>()) {
    throw_input_error(weights_path.string(), 0, "CRC-32C does not match the checkpoint's (corrupt)");
  }
  return {parse_safetensors(weights, weights_path.string()), state.dump()};
}

}  // namespace parkrl
