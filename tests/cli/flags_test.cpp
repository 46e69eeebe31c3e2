// The command line's contract (docs/input_limits.md, "Flags"), walked over
// every flag of every subcommand rather than listed by hand: a numeric flag
// given a value no count, size, time or seed can be (text, NaN, ±1e30, a
// number beyond 64 bits) is refused at parse time, by CLI11 or by the
// command's own checks, with the flag named in one line; never by another
// exception, and before any work.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <map>
#include <string>
#include <vector>

#include "cli/app.h"
#include "core/error.h"

namespace parkrl {
namespace {

// Arguments that parse for each subcommand: its required flags and
// positionals (nothing is read, nothing runs).
const std::map<std::string, std::vector<std::string>>& base_arguments() {
  static const std::map<std::string, std::vector<std::string>> base = {
      {"generate", {"--scenario", "s.yaml"}},
      {"bench", {"env"}},
      {"train", {"--config", "r.yaml"}},
      {"eval", {"--checkpoint", "run", "--scenario", "s.yaml"}},
      {"render", {"--from", "dir", "--out", "o"}},
      {"compare", {"a.json"}},
      {"drive", {}},
      {"plan", {}},
      {"tiers", {"bay", "--dir", "d"}},
      {"export", {"--checkpoint", "run", "--onnx", "m.onnx"}},
      {"scan", {"--scenario", "s.yaml"}},
  };
  return base;
}

// The subcommand's base arguments without `flag` (and its value).
std::vector<std::string> base_without(const std::string& sub, const std::string& flag) {
  std::vector<std::string> args = {sub};
  const std::vector<std::string>& base = base_arguments().at(sub);
  for (size_t i = 0; i < base.size(); ++i) {
    if (base[i] == flag) {
      ++i;  // its value
      continue;
    }
    args.push_back(base[i]);
  }
  return args;
}

// The parse's error message, or "" when the arguments were accepted.
std::string parse_error(const std::vector<std::string>& args) {
  CliApp cli;
  try {
    cli.parse(args);
  } catch (const CLI::ParseError& e) {
    return e.what();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CliFlagsTest, EveryBaseCommandLineParses) {
  CliApp cli;
  for (const CLI::App* sub : cli.app().get_subcommands({})) {
    ASSERT_TRUE(base_arguments().count(sub->get_name())) << "no base arguments for " << sub->get_name();
    EXPECT_EQ(parse_error(base_without(sub->get_name(), "")), "") << sub->get_name();
  }
}

TEST(CliFlagsTest, EveryNumericFlagRefusesHostileValuesNamingItself) {
  const std::vector<std::string> hostile = {"abc", "nan", "1e30", "-1e30", "99999999999999999999", "", "1.5x"};
  CliApp cli;
  int walked = 0;
  for (const CLI::App* sub : cli.app().get_subcommands({})) {
    for (const CLI::Option* opt : sub->get_options()) {
      if (opt->get_type_size() == 0 || opt->get_lnames().empty()) continue;  // a switch, a positional
      const std::string type = opt->get_type_name();
      if (type != "INT" && type != "UINT" && type != "FLOAT") continue;
      const std::string flag = "--" + opt->get_lnames().front();
      ++walked;
      for (const std::string& value : hostile) {
        std::vector<std::string> args = base_without(sub->get_name(), flag);
        args.push_back(flag);
        args.push_back(value);
        const std::string error = parse_error(args);
        EXPECT_NE(error.find(flag), std::string::npos)
            << sub->get_name() << " " << flag << " '" << value << "': " << (error.empty() ? "accepted" : error);
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
      }
    }
  }
  EXPECT_GE(walked, 50);  // the walk reached the flags (about 60 today)
}

TEST(CliFlagsTest, CountsAreBoundedAbove) {
  // One per bound of docs/input_limits.md's "Flags" that the walk's values
  // do not reach (they are whole numbers within 64 bits).
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"generate", "--scenario", "s.yaml", "--count", "100001"}, "--count must be in [1, 100000], found 100001"},
      {{"drive", "--episodes", "10001"}, "--episodes must be in [1, 10000], found 10001"},
      {{"drive", "--max-steps", "100001"}, "--max-steps must be in [0, 100000], found 100001"},
      {{"eval", "--checkpoint", "r", "--scenario", "s", "--images", "-1"}, "--images must be in [0, 10000], found -1"},
      {{"bench", "plan", "--episodes", "0"}, "--episodes must be in [1, 10000], found 0"},
      {{"bench", "env", "--threads", "257"}, "--threads must be in [0, 256], found 257"},
      {{"train", "--config", "r.yaml", "--envs", "4097"}, "--envs must be in [1, 4096], found 4097"},
      {{"train", "--resume", "--out", "r", "--threads", "-2"}, "--threads must be in [0, 256], found -2"},
      {{"train", "--config", "r.yaml", "--seed", "9007199254740993"},
       "--seed must be in [0, 9007199254740992], found 9007199254740993"},
      {{"scan", "--scenario", "s.yaml", "--drive-steps", "1000001"}, "--drive-steps must be in [0, 1000000], found 1000001"},
      {{"scan", "--scenario", "s.yaml", "--speed", "51"}, "--speed must be in [-50, 50], found 51"},
  };
  for (const auto& [args, want] : cases) EXPECT_EQ(parse_error(args), want);
}

TEST(CliFlagsTest, ChecksRunAtParseBeforeAnyFileIsRead) {
  // The scenario file does not exist: the flag's error comes first.
  EXPECT_EQ(parse_error({"generate", "--scenario", "/nonexistent.yaml", "--count", "0"}),
            "--count must be in [1, 100000], found 0");
  EXPECT_EQ(parse_error({"bench", "nope"}),
            "bench: unknown benchmark 'nope' (known: generate, sim, env, train, plan, clone, decide)");
  EXPECT_EQ(parse_error({"train", "--resume", "--out", "r", "--seed", "3"}),
            "--reward, --algo, --seed, --envs and --init-from cannot change on --resume");
}

}  // namespace
}  // namespace parkrl
