// safetensors, checkpoints and TensorBoard files: written, read back, and
// refused when damaged.
#include "trainer/io/checkpoint.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <cstring>
#include <fstream>

#include "core/text_file.h"
#include "test_paths.h"
#include "trainer/io/crc32c.h"
#include "trainer/io/tensorboard.h"

namespace parkrl {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) { return test::temp_dir("checkpoint_" + name); }

TensorMap sample_tensors() {
  const float w[6] = {1, 2, 3, 4, 5, 6};
  const double m[2] = {0.25, -1e300};
  return {{"layer.weight", Tensor::f32({2, 3}, w)}, {"stats.mean", Tensor::f64({2}, m)}};
}

TEST(SafetensorsTest, RoundTripsAndFollowsTheFormat) {
  const std::string bytes = safetensors_bytes(sample_tensors());
  uint64_t header_len = 0;
  std::memcpy(&header_len, bytes.data(), 8);
  EXPECT_EQ(header_len % 8, 0u);  // padded
  EXPECT_EQ(bytes.size(), 8 + header_len + 6 * 4 + 2 * 8);
  EXPECT_EQ(bytes[8], '{');
  const TensorMap back = parse_safetensors(bytes, "m.safetensors");
  EXPECT_EQ(back.at("layer.weight").shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(back.at("layer.weight").as_f32()[5], 6.0f);
  EXPECT_EQ(back.at("stats.mean").as_f64()[1], -1e300);
}

// Found by tools/fuzz.sh checkpoint: a header that is JSON but not an
// object escaped as nlohmann's invalid_iterator; a huge shape could
// overflow the element count.
TEST(SafetensorsTest, NonObjectHeaderAndHugeShapesAreBadInput) {
  auto file = [](const std::string& header, size_t data_bytes) {
    std::string out(8, '\0');
    const uint64_t len = header.size();
    std::memcpy(out.data(), &len, 8);
    return out + header + std::string(data_bytes, '\0');
  };
  EXPECT_EQ(test::message_of([&] { parse_safetensors(file("2", 0), "m.safetensors"); }),
            "m.safetensors: safetensors: the header is not a JSON object");
  EXPECT_EQ(test::message_of([&] { parse_safetensors(file("[1, 2]", 0), "m.safetensors"); }),
            "m.safetensors: safetensors: the header is not a JSON object");
  EXPECT_EQ(test::message_of([&] {
              parse_safetensors(file(R"({"w": {"dtype": "F32", "shape": [4294967296, 4294967296, 16], "data_offsets": [0, 8]}})", 8),
                                "m.safetensors");
            }),
            "m.safetensors: safetensors: tensor 'w' is larger than the data");
  EXPECT_EQ(test::message_of([&] {
              parse_safetensors(file(R"({"w": {"dtype": "F32", "shape": [-2, -1], "data_offsets": [0, 8]}})", 8), "m.safetensors");
            }),
            "m.safetensors: safetensors: tensor 'w' has a negative dimension");
}

TEST(SafetensorsTest, TruncatedOrInconsistentFilesAreRefused) {
  const std::string bytes = safetensors_bytes(sample_tensors());
  EXPECT_EQ(test::message_of([&] { parse_safetensors(bytes.substr(0, 5), "m.safetensors"); }),
            "m.safetensors: safetensors: shorter than its 8-byte header length (truncated?)");
  EXPECT_EQ(test::message_of([&] { parse_safetensors(bytes.substr(0, bytes.size() - 4), "m.safetensors"); }),
            "m.safetensors: safetensors: tensor 'stats.mean' lies outside the data (truncated?)");
  EXPECT_EQ(test::message_of([&] { parse_safetensors(bytes.substr(0, 40), "m.safetensors"); }),
            "m.safetensors: safetensors: header length 136 runs past the end of the file (truncated?)");
}

// A state.json field of the wrong type or range names state.json.
TEST(CheckpointTest, StateFieldsOfTheWrongTypeNameTheStateFile) {
  const fs::path run = fresh_dir("checkpoint_state_types");
  const fs::path state = run / "checkpoint" / "state.json";
  auto rewrite = [&](const std::string& from, const std::string& to) {
    save_checkpoint(run, sample_tensors(), R"({"step": 1})");
    std::ifstream in(state);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << text;
    text.replace(at, from.size(), to);
    std::ofstream(state) << text;
  };
  const size_t bytes = safetensors_bytes(sample_tensors(), {{"format", "parkrl.weights.v1"}}).size();
  const std::string field = "\"weights_bytes\": " + std::to_string(bytes);
  rewrite(field, "\"weights_bytes\": 18446744073709551616");
  EXPECT_EQ(test::message_of([&] { load_checkpoint(run); }),
            state.string() + ": 'weights_bytes' must be an unsigned integer of at most 18446744073709551615, found "
                             "1.8446744073709552e+19");
  rewrite(field, "\"weights_bytes\": \"nan\"");
  EXPECT_EQ(test::message_of([&] { load_checkpoint(run); }),
            state.string() + ": 'weights_bytes' must be an unsigned integer of at most 18446744073709551615, found \"nan\"");
  rewrite("\"ranks\": 1", "\"ranks\": null");
  EXPECT_EQ(test::message_of([&] { load_checkpoint(run); }),
            state.string() + ": 'ranks' must be an unsigned integer of at most 4096, found null");
  // A value of the wrong type is named by its JSON pointer, at its line in state.json.
  rewrite("\"ranks\": 1", "\"ranks\": 1");  // a fresh, well-formed state.json
  const std::string text = read_text_file(state.string());
  const int ranks_line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("\"ranks\""), '\n'));
  EXPECT_GT(ranks_line, 1);
  EXPECT_EQ(test::message_of([&] {
              read_state_fields(state.string(), [&] { (void)nlohmann::json::parse(text).at("ranks").get<std::string>(); });
            }),
            state.string() + ":" + std::to_string(ranks_line) + ": checkpoint state: /ranks: type must be string, but is number");
  EXPECT_EQ(test::message_of([&] {
              read_state_fields(state.string(), [] { (void)nlohmann::json::parse("{}").at("step").get<int>(); });
            }),
            state.string() + ": checkpoint state: key 'step' not found");
  fs::remove_all(run);
}

TEST(CheckpointTest, SavesLoadsAndRefusesDamage) {
  const fs::path run = fresh_dir("checkpoint");
  save_checkpoint(run, sample_tensors(), R"({"step": 42})");
  save_checkpoint(run, sample_tensors(), R"({"step": 43})");  // replaces the first
  const Checkpoint ck = load_checkpoint(run);
  EXPECT_NE(ck.state_json.find("\"step\":43"), std::string::npos);
  EXPECT_EQ(ck.tensors.at("layer.weight").as_f32()[0], 1.0f);
  EXPECT_FALSE(fs::exists(run / "checkpoint.new"));
  EXPECT_FALSE(fs::exists(run / "checkpoint.old"));
  // Truncated weights.
  const fs::path weights = run / "checkpoint" / "model.safetensors";
  const auto size = fs::file_size(weights);
  fs::resize_file(weights, size - 3);
  EXPECT_EQ(test::message_of([&] { load_checkpoint(run); }),
            weights.string() + ": has " + std::to_string(size - 3) + " bytes, the checkpoint says " + std::to_string(size) +
                " (truncated?)");
  // Same size, one byte changed.
  save_checkpoint(run, sample_tensors(), R"({"step": 44})");
  {
    std::fstream f(weights, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size) - 1);
    f.put('\x7f');
  }
  EXPECT_EQ(test::message_of([&] { load_checkpoint(run); }),
            weights.string() + ": CRC-32C does not match the checkpoint's (corrupt)");
  // A truncated state file.
  save_checkpoint(run, sample_tensors(), R"({"step": 45})");
  fs::resize_file(run / "checkpoint" / "state.json", 10);
  EXPECT_EQ(test::message_of([&] { load_checkpoint(run); }).substr(0, (run / "checkpoint/state.json").string().size() + 35),
            (run / "checkpoint/state.json").string() + ":2: column 9: malformed JSON: [json");
  const fs::path empty = fresh_dir("empty_run");
  EXPECT_EQ(test::message_of([&] { load_checkpoint(empty); }).find("no checkpoint"), empty.string().size() + 2);
  fs::remove_all(run);
}

TEST(TensorBoardTest, ScalarsReadBackWithValidCrcs) {
  const fs::path dir = fresh_dir("tb");
  std::string path;
  {
    TensorBoardWriter tb(dir.string());
    tb.scalar("success_rate", 0.75, 1024);
    tb.scalar("return_mean", -12.5, 2048);
    path = tb.path();
  }
  const std::vector<ScalarEvent> ev = read_tensorboard_scalars(path);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].tag, "success_rate");
  EXPECT_EQ(ev[0].value, 0.75);
  EXPECT_EQ(ev[0].step, 1024);
  EXPECT_EQ(ev[1].value, -12.5);
  // The CRC-32C of "123456789" is 0xE3069283 (the standard check value).
  EXPECT_EQ(crc32c("123456789", 9), 0xE3069283u);
  Crc32c parts;  // over two buffers in turn: the same
  parts.update("12345", 5);
  parts.update("6789", 4);
  EXPECT_EQ(parts.value(), 0xE3069283u);
  fs::resize_file(path, fs::file_size(path) - 2);
  EXPECT_THROW(read_tensorboard_scalars(path), std::runtime_error);
  fs::remove_all(dir);
}

// Each --resume added an event file (28 after 25 resumes).
TEST(TensorBoardTest, ResumeAppendsToOneFileUpToTheCheckpointStep) {
  const fs::path dir = fresh_dir("tb_resume");
  std::string path;
  {
    TensorBoardWriter tb(dir.string());
    for (int64_t step : {100, 200, 300}) tb.scalar("success_rate", 0.1, step);
    path = tb.path();
  }
  // A crash cut the last record short; the checkpoint was at step 200.
  fs::resize_file(path, fs::file_size(path) - 3);
  {
    TensorBoardWriter tb(dir.string(), 200);
    EXPECT_EQ(tb.path(), path);
    tb.scalar("success_rate", 0.2, 300);
  }
  for (int resume = 0; resume < 3; ++resume) TensorBoardWriter(dir.string(), 300).scalar("success_rate", 0.3, 400 + resume);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().filename().string().rfind("events.", 0) == 0;
  EXPECT_EQ(files, 1);
  const std::vector<ScalarEvent> ev = read_tensorboard_scalars(path);
  ASSERT_EQ(ev.size(), 4u);  // 100, 200, the resumed 300, and the last resume's 402 (earlier 400, 401 were past 300)
  EXPECT_EQ(ev[1].step, 200);
  EXPECT_EQ(ev[2].step, 300);
  EXPECT_FLOAT_EQ(static_cast<float>(ev[2].value), 0.2f);
  EXPECT_EQ(ev[3].step, 402);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace parkrl
