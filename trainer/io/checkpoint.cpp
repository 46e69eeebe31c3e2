#include "trainer/io/checkpoint.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/json_text.h"
#include "core/text_file.h"
#include "trainer/io/crc32c.h"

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

void save_checkpoint(const fs::path& run_dir, const TensorMap& tensors, const std::string& state_json,
                     const std::vector<RankCheckpoint>& other_ranks) {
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
  state["ranks"] = other_ranks.size() + 1;
  nlohmann::json rank_files = nlohmann::json::array();
  for (size_t r = 0; r < other_ranks.size(); ++r) {
    const RankCheckpoint& rc = other_ranks[r];
    const std::string name = "rank_" + std::to_string(r + 1);
    write_file(fresh / (name + ".safetensors"), rc.weights_bytes);
    write_file(fresh / (name + ".json"), rc.state_json);
    rank_files.push_back({{"weights_bytes", rc.weights_bytes.size()},
                          {"weights_crc32c", crc32c(rc.weights_bytes.data(), rc.weights_bytes.size())}});
  }
  state["rank_files"] = std::move(rank_files);
  write_file(fresh / "state.json", state.dump(1) + "\n");
  // Swap: the old checkpoint stays until the new one is in place.
  fs::remove_all(old);
  if (fs::exists(final_dir)) fs::rename(final_dir, old);
  fs::rename(fresh, final_dir);
  fs::remove_all(old);
}

namespace {
// A weights file whose size and CRC-32C must be those `expected` records.
// An unsigned field of a state file: a float, a string, a negative number or
// one past `max` (2^64 reads as a float) is bad input there, not a cast.
uint64_t unsigned_field(const nlohmann::json& j, const char* key, uint64_t max, const std::string& state_file) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number_unsigned() || it->get<uint64_t>() > max) {
    throw_input_error(state_file, 0, std::string("'") + key + "' must be an unsigned integer of at most " +
                                         std::to_string(max) + ", found " + (it == j.end() ? "nothing" : it->dump()));
  }
  return it->get<uint64_t>();
}

TensorMap read_checked_weights(const fs::path& path, const nlohmann::json& expected, const std::string& state_file) {
  const uint64_t bytes = unsigned_field(expected, "weights_bytes", UINT64_MAX, state_file);
  const uint64_t crc = unsigned_field(expected, "weights_crc32c", UINT32_MAX, state_file);
  const std::string weights = read_file(path);
  if (weights.size() != bytes) {
    throw_input_error(path.string(), 0, "has " + std::to_string(weights.size()) + " bytes, the checkpoint says " +
                                            std::to_string(bytes) + " (truncated?)");
  }
  if (crc32c(weights.data(), weights.size()) != crc) {
    throw_input_error(path.string(), 0, "CRC-32C does not match the checkpoint's (corrupt)");
  }
  return parse_safetensors(weights, path.string());
}
}  // namespace

std::string state_file(const fs::path& run_dir) { return (checkpoint_dir(run_dir) / "state.json").string(); }
std::string weights_file(const fs::path& run_dir) { return (checkpoint_dir(run_dir) / "model.safetensors").string(); }

void read_state_fields(const std::string& state_file, const std::function<void()>& read) {
  try {
    read();
  } catch (const nlohmann::json::exception& e) {
    // The error path only: the file is read again to find the value's line.
    std::string text;
    try {
      text = read_text_file(state_file);
    } catch (const InputError&) {
    }
    throw_json_error(state_file, text, "checkpoint state", e);
  }
}

Checkpoint load_checkpoint(const fs::path& run_dir) {
  fs::path dir = checkpoint_dir(run_dir);
  // A crash between the two renames leaves only checkpoint.old: use it.
  if (!fs::exists(dir) && fs::exists(run_dir / "checkpoint.old")) dir = run_dir / "checkpoint.old";
  if (!fs::exists(dir / "state.json")) {
    throw_input_error(run_dir.string(), 0, "no checkpoint (expected " + (dir / "state.json").string() + ")");
  }
  const std::string state_path = (dir / "state.json").string();
  const nlohmann::json state = parse_json_text<nlohmann::json>(read_file(dir / "state.json"), state_path);
  if (!state.is_object() || !state.contains("weights_bytes") || !state.contains("weights_crc32c")) {
    throw_input_error(state_path, 0, "not a parkrl checkpoint state (no weights_bytes / weights_crc32c)");
  }
  if (state.contains("ranks")) unsigned_field(state, "ranks", 4096, state_path);
  return {read_checked_weights(dir / "model.safetensors", state, state_path), state.dump()};
}

Checkpoint load_rank_checkpoint(const fs::path& run_dir, int rank) {
  const Checkpoint main = load_checkpoint(run_dir);
  const nlohmann::json state = nlohmann::json::parse(main.state_json);
  const std::string state_path = state_file(run_dir);
  const int ranks = state.contains("ranks") ? static_cast<int>(unsigned_field(state, "ranks", 4096, state_path)) : 1;
  const fs::path dir = checkpoint_dir(run_dir);
  if (rank < 1 || rank >= ranks) {
    throw_input_error(state_path, 0, "written by " + std::to_string(ranks) + " rank(s), it has no rank " +
                                                            std::to_string(rank) + "; resume with as many ranks");
  }
  const std::string name = "rank_" + std::to_string(rank);
  const fs::path json_path = dir / (name + ".json");
  Checkpoint c;
  c.state_json = parse_json_text<nlohmann::json>(read_file(json_path), json_path.string()).dump();
  const auto files = state.find("rank_files");
  if (files == state.end() || !files->is_array() || files->size() < static_cast<size_t>(rank) || !(*files)[rank - 1].is_object()) {
    throw_input_error(state_path, 0, "'rank_files' must list the files of every rank");
  }
  c.tensors = read_checked_weights(dir / (name + ".safetensors"), (*files)[rank - 1], state_path);
  return c;
}

}  // namespace parkrl
