// parkrl: parse flags, call the library, print, return a status
// (0 ok, 2 bad input, 1 internal failure).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <map>

#include "cli/commands.h"
#include "core/error.h"
#include "trainer/rl/communicator.h"

namespace {

// "afile/sub: cannot create directories: Not a directory" from the
// library's "filesystem error: cannot create directories: Not a directory [afile/sub]".
std::string filesystem_message(const std::filesystem::filesystem_error& e) {
  std::string what = e.what();
  const std::string prefix = "filesystem error: ";
  if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
  const size_t bracket = what.find(" [");
  if (bracket != std::string::npos) what.erase(bracket);
  return e.path1().empty() ? what : e.path1().string() + ": " + what;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"parkrl: learn to park a car in SUMO-defined lots", "parkrl"};
  app.require_subcommand(1);
  // Every option's --help shows its default (subcommands inherit this).
  app.option_defaults()->always_capture_default();
  std::map<CLI::App*, parkrl::CommandRun> commands;
  auto add = [&](const char* name, const char* help, parkrl::CommandRun (*make)(CLI::App&)) {
    CLI::App* sub = app.add_subcommand(name, help);
    commands[sub] = make(*sub);
  };
  add("generate", "generate seeded scenarios from a scenario spec", parkrl::add_generate_command);
  add("bench", "measure: generate, sim, env, train (also under mpirun), plan, clone", parkrl::add_bench_command);
  add("train", "train a policy (PPO or SAC) from a run YAML", parkrl::add_train_command);
  add("eval", "evaluate a trained policy on held-out scenarios", parkrl::add_eval_command);
  add("render", "bird's-eye images, montages, overlays, videos and learning curves", parkrl::add_render_command);
  add("compare", "compare runs: Welch's t, Cohen's d, success differences, IQM", parkrl::add_compare_command);
  add("drive", "drive a built-in controller (scripted, planner, guide, replan, standstill, random) in the environment",
      parkrl::add_drive_command);
  add("plan", "Hybrid A* paths for generated scenarios (path.json and a bird's-eye PNG)", parkrl::add_plan_command);
  add("tiers", "the tiers table from tools/benchmark_tiers.sh's outputs (paired time to park)", parkrl::add_tiers_command);
  add("export", "a trained policy as an ONNX model (normaliser, actor, action mapping)", parkrl::add_export_command);
  add("scan", "one range scan of a generated scenario, printed and saved as PCD", parkrl::add_scan_command);
  if (argc == 1) {  // no subcommand: say which there are
    std::cerr << app.help();
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    for (auto& [sub, run] : commands) {
      if (sub->parsed()) return run();
    }
  } catch (const parkrl::SharedInputError& e) {
    // Every rank of an MPI job has it; rank 0 says it.
    if (parkrl::process_communicator().root()) std::cerr << "parkrl: error: " << e.what() << "\n";
    return 2;
  } catch (const parkrl::InputError& e) {
    std::cerr << "parkrl: error: " << e.what() << "\n";
    parkrl::abort_job(2);  // under MPI: this rank alone may have it
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that cannot be made or written (a file where a
    // folder should be, no permission): bad input, named by its path.
    std::cerr << "parkrl: error: " << filesystem_message(e) << "\n";
    parkrl::abort_job(2);
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "parkrl: internal error: " << e.what() << "\n";
    parkrl::abort_job(1);  // the other ranks would wait for this one forever
    return 1;
  }
  return 1;
}
