#include "cli/app.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <type_traits>

namespace parkrl {

namespace {

// CLI11 keeps an option's default when it is given an empty value, and
// saturates an unsigned one beyond 64 bits; a whole number is read here
// in full or refused, so that `--count "$unset"` or a seed of 2^64 cannot
// run silently with another value.
template <typename Int>
std::string whole_number_error(const std::string& text) {
  if (text.empty()) return "a value is required, found ''";
  if (std::is_unsigned_v<Int> && text.front() == '-') return "must be >= 0, found '" + text + "'";
  Int value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range) return "'" + text + "' is outside the flag's type";
  if (ec != std::errc() || ptr != end) return "must be a whole number, found '" + text + "'";
  return "";
}

// Every numeric flag of every command, so that a new flag has it too.
void check_numbers(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({})) {
    for (CLI::Option* opt : sub->get_options({})) {
      if (opt->get_type_size() == 0) continue;  // a switch
      const std::string type = opt->get_type_name();
      if (type == "INT") {
        opt->check(CLI::Validator(whole_number_error<int64_t>, "", "whole number"));
      } else if (type == "UINT") {
        opt->check(CLI::Validator(whole_number_error<uint64_t>, "", "whole number"));
      } else if (type == "FLOAT") {
        opt->check(CLI::Validator([](const std::string& s) { return s.empty() ? "a value is required, found ''" : ""; },
                                  "", "number"));
      }
    }
  }
}

}  // namespace

CliApp::CliApp() : app_(std::make_unique<CLI::App>("parkrl: learn to park a car in SUMO-defined lots", "parkrl")) {
  app_->require_subcommand(1);
  // Every option's --help shows its default (subcommands inherit this).
  app_->option_defaults()->always_capture_default();
  // One line, as every other bad input: CLI11's message names the flag.
  app_->failure_message([](const CLI::App*, const CLI::Error& e) { return "parkrl: error: " + std::string(e.what()) + "\n"; });
  auto add = [&](const char* name, const char* help, CommandRun (*make)(CLI::App&)) {
    CLI::App* sub = app_->add_subcommand(name, help);
    commands_[sub] = make(*sub);
  };
  add("generate", "generate seeded scenarios from a scenario spec", add_generate_command);
  add("bench", "measure: generate, sim, env, train (also under mpirun), plan, clone", add_bench_command);
  add("train", "train a policy (PPO or SAC) from a run YAML", add_train_command);
  add("eval", "evaluate a trained policy on held-out scenarios", add_eval_command);
  add("render", "bird's-eye images, montages, overlays, videos and learning curves", add_render_command);
  add("compare", "compare runs: Welch's t, Cohen's d, success differences, IQM", add_compare_command);
  add("drive", "drive a built-in controller (scripted, planner, guide, replan, standstill, random) in the environment",
      add_drive_command);
  add("plan", "Hybrid A* paths for generated scenarios (path.json and a bird's-eye PNG)", add_plan_command);
  add("tiers", "the tiers table from tools/benchmark_tiers.sh's outputs (paired time to park)", add_tiers_command);
  add("export", "a trained policy as an ONNX model (normaliser, actor, action mapping)", add_export_command);
  add("scan", "one range scan of a generated scenario, printed and saved as PCD", add_scan_command);
  check_numbers(*app_);
}

CliApp::~CliApp() = default;

void CliApp::parse(int argc, const char* const* argv) { app_->parse(argc, argv); }

void CliApp::parse(std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  app_->parse(args);
}

int CliApp::run() {
  for (auto& [sub, run] : commands_) {
    if (sub->parsed()) return run();
  }
  return 1;  // require_subcommand(1): not reached after a parse
}

}  // namespace parkrl
