// Every key of every shipped run file, given hostile values (0, -1, huge,
// NaN, a string, a list, a mapping): the reader either takes the value or
// refuses it as bad input naming that key; nothing else escapes it. The
// keys are the ones the shipped files use, so a key added to a shipped run
// file is walked too.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "test_paths.h"
#include "trainer/train_config.h"

namespace parkrl {
namespace {

namespace fs = std::filesystem;

// The dotted paths of the leaves (scalars and lists) under `node`.
void leaves(const YAML::Node& node, const std::string& prefix, std::vector<std::string>* out) {
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap()) {
      leaves(kv.second, key, out);
    } else {
      out->push_back(key);
    }
  }
}

// A deep copy of `root` with the leaf at `path` replaced by `value`.
YAML::Node with_value(const YAML::Node& root, const std::string& path, const YAML::Node& value) {
  YAML::Node copy = YAML::Clone(root);
  YAML::Node at = copy;
  std::string rest = path;
  for (size_t dot; (dot = rest.find('.')) != std::string::npos; rest.erase(0, dot + 1)) at.reset(at[rest.substr(0, dot)]);
  at[rest] = value;
  return copy;
}

TEST(RunFileKeys, HostileValuesAreTakenOrRefusedAtTheirKey) {
  const std::vector<std::string> hostile = {"0", "-1", "1e300", ".nan", "abc", "[1, 2]", "{a: 1}"};
  // Keys whose value is a file: a value that is no file is named as the file it is not.
  const std::vector<std::string> path_keys = {"scenario", "curriculum", "hyperparameters", "init_from"};
  int cases = 0, refused = 0;
  for (const auto& entry : fs::directory_iterator(test::source_path("scenarios/runs"))) {
    const std::string file = entry.path().string();
    const YAML::Node root = YAML::LoadFile(file);
    std::vector<std::string> keys;
    leaves(root, "", &keys);
    for (const std::string& key : keys) {
      const bool path_key = std::find(path_keys.begin(), path_keys.end(), key) != path_keys.end();
      for (const std::string& value : hostile) {
        YAML::Emitter out;
        out << with_value(root, key, YAML::Load(value));
        ++cases;
        try {
          parse_train_config(out.c_str(), file);
        } catch (const InputError& e) {
          ++refused;
          const std::string message = e.what();
          const bool names_key = message.find("key '" + key + "'") != std::string::npos;
          const bool names_file = path_key && message.find(value) != std::string::npos;
          EXPECT_TRUE(names_key || names_file) << file << ": " << key << ": " << value << ": " << message;
        } catch (const std::exception& e) {
          ADD_FAILURE() << file << ": " << key << ": " << value << ": not bad input: " << e.what();
        }
      }
    }
  }
  EXPECT_GT(cases, 1000);
  EXPECT_GT(refused, cases / 2);
}

// An env: mapping on its own (the Python module's env= overrides): the run
// file's keys with the run file's checks, on top of the config given.
TEST(RunFileKeys, AnEnvMappingAloneIsReadWithTheRunFilesChecks) {
  EnvConfig e;
  e.max_steps = 123;
  read_env_config(R"({"observation": "slot", "rewards": {"pose_success": 7}})", "<env>", &e);
  EXPECT_EQ(e.observation, ObservationKind::kSlot);
  EXPECT_DOUBLE_EQ(e.rewards.pose_success, 7.0);
  EXPECT_EQ(e.max_steps, 123);  // untouched
  EXPECT_EQ(test::message_of([&] { read_env_config("{observaton: slot}", "<env>", &e); }),
            "<env>:1: key 'env.observaton': is not a known key");
  EXPECT_EQ(test::message_of([&] { read_env_config("{max_steps: 0}", "<env>", &e); }).rfind("<env>:1: key 'env.max_steps'", 0), 0u);
}

}  // namespace
}  // namespace parkrl
